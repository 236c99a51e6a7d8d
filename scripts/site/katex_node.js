// Build-time math typesetting: the vendored KaTeX (docs/assets/katex/katex.min.js) run by Node.
// Protocol (used by scripts/site/katex_render.py): one JSON array per input line, each item
// [tex, display]; one JSON array per output line, each item {"html": ...} or {"error": ...}.
// One process serves a whole build, so KaTeX is loaded once.
"use strict";
const path = require("path");
const readline = require("readline");
const katex = require(path.resolve(process.argv[2]));

const rl = readline.createInterface({ input: process.stdin, terminal: false });
rl.on("line", (line) => {
  const out = JSON.parse(line).map(([tex, display]) => {
    try {
      return {
        html: katex.renderToString(tex, {
          displayMode: display,
          output: "htmlAndMathml", // MathML stays for screen readers
          throwOnError: true,
          strict: "ignore",
        }),
      };
    } catch (err) {
      return { error: String(err && err.message ? err.message : err) };
    }
  });
  process.stdout.write(JSON.stringify(out) + "\n");
});

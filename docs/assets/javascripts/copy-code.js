// Copy buttons copy the code only (issue 18): for interactive examples (pycon blocks), the
// text a click on Material's copy button puts on the clipboard drops the ">>> " and "... "
// prompts and the output lines, so that it pastes into a script or a plain Python prompt.
//
// Material copies the "data-copy" attribute of the code element when it has one (its
// documented hook), else the element's text; this script sets that attribute from Pygments'
// token classes: "gp" marks a prompt, a line without one is output. A compound statement
// (continuation lines) is followed by an empty line, which the interactive interpreter needs
// to end it before the next statement.
(function () {
  "use strict";

  function codeOnly(code) {
    const lines = [{ prompt: null, text: "" }];
    const walker = document.createTreeWalker(code, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const token = node.parentElement.closest("span[class]");
      const isPrompt = token !== null && token.classList.contains("gp");
      node.data.split("\n").forEach((piece, k) => {
        if (k > 0) lines.push({ prompt: null, text: "" });
        const line = lines[lines.length - 1];
        if (isPrompt) line.prompt = piece.trim();
        else line.text += piece;
      });
    }
    const out = [];
    let inBlock = false;
    for (const line of lines) {
      if (line.prompt === null) continue; // output
      if (line.prompt === ">>>" && inBlock) out.push("");
      inBlock = line.prompt === "...";
      out.push(line.text);
    }
    return out.join("\n") + "\n";
  }

  function mark(root) {
    root.querySelectorAll(".language-pycon pre > code").forEach((code) => {
      if (code.querySelector(".gp")) code.setAttribute("data-copy", codeOnly(code));
    });
  }

  // Material's document$ emits on every page (also with instant navigation); without it
  // (a page read outside the theme) mark the page once it is parsed.
  if (typeof document$ !== "undefined") {
    document$.subscribe(({ body }) => mark(body));
  } else if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", () => mark(document.body));
  } else {
    mark(document.body);
  }

  // Material puts each code block's copy button in a <nav> of its own, unnamed: several
  // navigation landmarks that cannot be told apart (axe: landmark-unique). Each gets the name
  // of what it serves, numbered in page order, as soon as the theme adds it.
  const nameCodeNavs = () => {
    document.querySelectorAll(".md-code__nav").forEach((nav, i) => {
      const name = `Code block ${i + 1}`;
      if (nav.getAttribute("aria-label") !== name) nav.setAttribute("aria-label", name);
    });
  };
  new MutationObserver((records) => {
    if (records.some((r) => [...r.addedNodes].some((n) => n.nodeType === 1 &&
        (n.matches(".md-code__nav") || n.querySelector(".md-code__nav"))))) nameCodeNavs();
  }).observe(document.documentElement, { subtree: true, childList: true });
  nameCodeNavs();
})();

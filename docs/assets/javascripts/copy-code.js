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

  // Marked a few blocks at a time while the browser is idle (a lecture has dozens, and one
  // pass at load was a long task on a phone), and a block whose copy button is clicked before
  // its turn is marked first (a capturing listener runs before the theme's). When every block
  // is marked, <html data-fb-copy="done"> says so (the tests wait for it).
  const idle = window.requestIdleCallback
    ? (f) => requestIdleCallback(f, { timeout: 1000 })
    : (f) => setTimeout(() => f({ timeRemaining: () => 8 }), 0);
  const pending = new Set();
  const markOne = (code) => {
    if (code.querySelector(".gp")) code.setAttribute("data-copy", codeOnly(code));
  };
  const step = (deadline) => {
    for (const code of pending) {
      pending.delete(code);
      markOne(code);
      if (deadline.timeRemaining() < 2) break;
    }
    if (pending.size) idle(step);
    else document.documentElement.setAttribute("data-fb-copy", "done");
  };
  function mark(root) {
    document.documentElement.removeAttribute("data-fb-copy");
    root.querySelectorAll(".language-pycon pre > code").forEach((code) => pending.add(code));
    idle(step);
  }
  addEventListener("click", (event) => {
    const button = event.target instanceof Element &&
      event.target.closest("[data-clipboard-target]");
    const code = button && document.querySelector(button.getAttribute("data-clipboard-target"));
    if (code && pending.delete(code)) markOne(code);
  }, true);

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

// Wide content that scrolls sideways (a display equation, a table or a code block wider than
// the column) becomes a named region that takes keyboard focus, so that it can be scrolled
// without a mouse (WCAG 2.1.1), and gets a data-fb-scroll attribute, whose CSS draws the cue (not a class:
// Material styles only tables without one).
// Content that fits is left alone (no extra tab stop). Re-checked when the window resizes.
(() => {
  const SELECTOR = ".katex-display, div.arithmatex, .fb-table, .md-typeset__scrollwrap, " +
    ".md-typeset pre > code";
  const label = (el) => {
    if (el.matches("code")) return "Code, scrolls sideways";
    const eq = el.closest("[id^='eq-']");
    if (eq) return `Equation (${eq.id.slice(3)}) region, scrolls sideways`;
    if (el.matches(".katex-display, div.arithmatex")) return "Formula, scrolls sideways";
    const caption = el.querySelector("caption");
    const t = caption ? caption.textContent.trim().split(".")[0] : "Table";
    return `${t}, scrolls sideways`;
  };
  const mark = () => {
    let n = 0;  // region names must be unique on the page (axe: landmark-unique)
    for (const el of document.querySelectorAll(SELECTOR)) {
      const ox = getComputedStyle(el).overflowX;
      const wide = (ox === "auto" || ox === "scroll") && el.scrollWidth > el.clientWidth + 1;
      if (wide) {
        n += 1;
        el.setAttribute("data-fb-scroll", "");
        el.setAttribute("tabindex", "0");
        el.setAttribute("role", "region");
        el.setAttribute("aria-label", label(el).replace(",", ` ${n},`));
      } else if (el.hasAttribute("data-fb-scroll")) {
        el.removeAttribute("data-fb-scroll");
        for (const a of ["tabindex", "role", "aria-label"]) el.removeAttribute(a);
      }
    }
  };
  let queued = false;
  const later = () => {
    if (!queued) { queued = true; requestAnimationFrame(() => { queued = false; mark(); }); }
  };
  // Material's code blocks drop their tabindex where the device has no hover (phones): put
  // it back on the boxes that scroll.
  new MutationObserver((records) => {
    for (const { target } of records) {
      if (target.hasAttribute("data-fb-scroll") && target.getAttribute("tabindex") !== "0") {
        target.setAttribute("tabindex", "0");
      }
    }
  }).observe(document.documentElement, { subtree: true, attributeFilter: ["tabindex"] });
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", mark);
  else mark();
  addEventListener("load", mark);
  addEventListener("resize", later);
  if (document.fonts) document.fonts.ready.then(mark);
})();

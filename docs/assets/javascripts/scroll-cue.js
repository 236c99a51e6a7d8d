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
  // Boxes are measured a few at a time, and changed after each batch's measurements: a change
  // between two measurements would make the browser lay the page out again for each box, and
  // one long pass over a lecture (200 formulas, 17,000 nodes) held the main thread for
  // seconds (Lighthouse's total blocking time). A box's own size is read as laid out, so
  // nothing on the page may skip layout (no content-visibility: auto). When the
  // whole page is marked, <html data-fb-scroll-cue="done"> says so (the tests wait for it).
  let pass = 0;
  const mark = () => {
    const boxes = [...document.querySelectorAll(SELECTOR)];
    const me = ++pass;
    let i = 0, n = 0;  // n: region names must be unique on the page (axe: landmark-unique)
    document.documentElement.removeAttribute("data-fb-scroll-cue");
    const batch = () => {
      if (me !== pass) return;  // a newer pass (the window was resized) took over
      const t0 = performance.now(), seen = [];
      while (i < boxes.length && (seen.length === 0 || performance.now() - t0 < 8)) {
        const el = boxes[i++];
        const ox = getComputedStyle(el).overflowX;
        seen.push([el, (ox === "auto" || ox === "scroll") && el.scrollWidth > el.clientWidth + 1]);
      }
      for (const [el, wide] of seen) {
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
      if (i < boxes.length) setTimeout(batch, 0);
      else document.documentElement.setAttribute("data-fb-scroll-cue", "done");
    };
    batch();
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
  // widths are final once the page and its fonts have loaded: one pass then
  const loaded = new Promise((ok) => {
    if (document.readyState === "complete") ok(); else addEventListener("load", ok);
  });
  Promise.all([loaded, document.fonts ? document.fonts.ready : null]).then(mark);
  addEventListener("resize", later);
})();

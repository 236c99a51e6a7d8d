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
  // The page's blocks below the first screen skip layout until they come near the viewport
  // (content-visibility: auto in fourbar.css: a lecture holds 200 formulas, 17,000 nodes, and
  // laying out one display takes a phone tens of milliseconds). Measuring a box lays it out,
  // so a box is measured only when it is about to be seen: when it comes within a screen of
  // the viewport (an IntersectionObserver), or when keyboard focus lands just before it (so
  // Tab always reaches the next wide box). Each batch is measured first and changed after:
  // a change between two measurements would lay the page out again. No task is long
  // (Lighthouse's total blocking time). When every box has been measured (the reader has
  // been through the page), <html data-fb-scroll-cue="done"> says so; the tests scroll
  // through the page, as a reader does, and wait for it.
  let pass = 0, n = 0;  // n: region names must be unique on the page (axe: landmark-unique)
  let todo = new Set(), observer = null;
  const write = (seen) => {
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
  };
  const wideness = (el) => {
    const ox = getComputedStyle(el).overflowX;
    return (ox === "auto" || ox === "scroll") && el.scrollWidth > el.clientWidth + 1;
  };
  const hidden = (el) => el.checkVisibility ? !el.checkVisibility() : !el.getClientRects().length;
  const take = (boxes) => {
    const seen = [];
    for (const el of boxes) {
      if (!todo.delete(el)) continue;
      if (observer) observer.unobserve(el);
      seen.push([el, wideness(el)]);
    }
    write(seen);
    // a box that is not shown (a folded answer, another content tab) is measured when it is
    // shown and comes into view; until then it cannot scroll, so the page counts as marked
    if ([...todo].every(hidden)) {
      if (!todo.size && observer) observer.disconnect();
      document.documentElement.setAttribute("data-fb-scroll-cue", "done");
    }
  };
  const mark = () => {
    const me = ++pass;
    n = 0;
    document.documentElement.removeAttribute("data-fb-scroll-cue");
    if (observer) observer.disconnect();
    todo = new Set(document.querySelectorAll(SELECTOR));
    if (!("IntersectionObserver" in window)) { take([...todo]); return; }
    observer = new IntersectionObserver((entries) => {
      if (me === pass) take(entries.filter((e) => e.isIntersecting).map((e) => e.target));
    }, { rootMargin: "100% 0px" });
    for (const el of todo) observer.observe(el);
    take([]);
  };
  // Focus about to move past unmeasured boxes: measure the next few after the focused element.
  addEventListener("focusin", (e) => {
    if (!todo.size || !(e.target instanceof Element)) return;
    const after = [...todo].filter((el) =>
      e.target.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING);
    take(after.slice(0, 4));
  });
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

// Typeset the math of every page with the vendored KaTeX (no request to another host).
// pymdownx.arithmatex (generic mode) and the fourbar computed blocks both write \( \) and \[ \].
// A TeX error leaves the source in place and is reported on the console (auto-render calls
// errorCallback for a ParseError when throwOnError is true), so the browser test sees it.
document$.subscribe(({ body }) => {
  renderMathInElement(body, {
    delimiters: [
      { left: "\\[", right: "\\]", display: true },
      { left: "\\(", right: "\\)", display: false },
    ],
    throwOnError: true,
    errorCallback: (msg, err) => console.error("KaTeX: " + msg, err),
  });
});

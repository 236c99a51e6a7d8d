/* fourbar explorer: any planar 4R linkage, drawn to scale with its six instant centres, the four
 * Aronhold-Kennedy lines and the collineation axis; all twelve signed velocity ratios, the joint
 * rates and accelerations, and the extremes of the whole motion on a plot against theta1.
 *
 * Every number comes from FourbarKernel (fourbar-kernel.js), generated from the package's sympy
 * derivations (fourbar.content.jskernel); this file only draws, lays out labels and handles
 * input. No fetch: it works offline and from file://.
 *
 * Markup: <div class="fourbar-explorer" data-a="5,6,8,2" [data-theta1="45"] [data-mode="minus"]
 *          [data-coupler="3,1"]>
 * On the explorer page (an element .fbx-page-marker is present) the first explorer keeps its
 * state in the URL (?a=5,6,8,2&theta1=45&mode=minus&omega1=1&alpha1=0&coupler=3,1).
 *
 * Testing contract (the first explorer of the page):
 *   window.fourbarExplorer.state()   -> the object of `fourbar analyze --json` for the view
 *                                       (with --coupler U V when a coupler point is shown)
 *   window.fourbarExplorer.set({a, theta1, mode, omega1, alpha1, coupler: [U, V] | null})
 *                                    -> state() after the change
 *   window.fourbarExplorer.extrema() -> the object of `fourbar extrema --json`
 *   window.fourbarExplorer.couplerCurve() -> the coupler curve as drawn, in linkage units:
 *                                       {uv, branches: [{mode, points: [[x, y], ...]}]} or null
 */
(function () {
  "use strict";

  var NS = "http://www.w3.org/2000/svg";
  var MINUS = "\u2212";
  var SUB = { "1": "\u2081", "2": "\u2082", "3": "\u2083", "4": "\u2084" };
  var W = 560, H = 400, PW = 560, PH = 210;
  var LINE_NAMES = ["P13-P14-P34", "P24-P12-P14", "P13-P12-P23", "P24-P23-P34"];

  function sub(s) { return String(s).replace(/[1-4]/g, function (c) { return SUB[c]; }); }
  function el(tag, attrs, parent, svg) {
    var e = svg ? document.createElementNS(NS, tag) : document.createElement(tag);
    for (var k in attrs) { if (Object.prototype.hasOwnProperty.call(attrs, k)) { e.setAttribute(k, attrs[k]); } }
    if (parent) { parent.appendChild(e); }
    return e;
  }
  function txt(parent, s) { parent.appendChild(document.createTextNode(s)); return parent; }
  function fmt(v, nd) {
    if (v === Infinity) { return "\u221e"; }
    if (v === -Infinity) { return MINUS + "\u221e"; }
    if (v === null || v === undefined || isNaN(v)) { return "undefined"; }
    var s = Math.abs(v) >= 1e6 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toPrecision(6) : v.toFixed(nd);
    if (/^-0\.?0*$/.test(s)) { s = s.slice(1); }
    return s.replace("-", MINUS);
  }
  /* an angle in (-180, 180], the book's range for the explorer */
  function half(d) {
    var x = d % 360;
    if (x <= -180) { x += 360; }
    if (x > 180) { x -= 360; }
    return x;
  }
  function num(s) { return Number(String(s).replace("\u2212", "-")); }
  /* a coupler point [u, v] from "3,1" (or an array), or null */
  function pointOf(x) {
    if (x === null || x === undefined || x === "") { return null; }
    var p = (Array.isArray(x) ? x : String(x).split(",")).map(num);
    return p.length === 2 && isFinite(p[0]) && isFinite(p[1]) ? p : null;
  }

  function mount(root, K, primary) {
    var S = {
      a: (root.getAttribute("data-a") || "5,6,8,2").split(",").map(Number),
      theta1: Number(root.getAttribute("data-theta1") || 45),
      mode: root.getAttribute("data-mode") || "minus",
      omega1: 1, alpha1: 0,
      coupler: pointOf(root.getAttribute("data-coupler")), showV: false, showA: false
    };
    if (primary && location.search) {
      var q = new URLSearchParams(location.search);
      if (q.get("a")) { S.a = q.get("a").split(",").map(Number); }
      ["theta1", "omega1", "alpha1"].forEach(function (k) { if (q.get(k) !== null) { S[k] = Number(q.get(k)); } });
      if (q.get("mode")) { S.mode = q.get("mode"); }
      if (q.get("coupler")) { S.coupler = pointOf(q.get("coupler")); }
    }
    try { K.grashof(S.a); } catch (e) { S.a = [5, 6, 8, 2]; }
    var cache = {};
    root.innerHTML = "";
    root.classList.add("fbx-full");
    var uid = "fbx" + Math.random().toString(36).slice(2, 8);

    /* ---- controls ---- */
    var controls = el("div", { "class": "fbx-controls" }, root);
    var lengths = el("fieldset", { "class": "fbx-lengths" }, controls);
    txt(el("legend", {}, lengths), "Link lengths");
    var lenInputs = [], lenSliders = [];
    ["input a\u2081", "coupler a\u2082", "output a\u2083", "ground a\u2084"].forEach(function (name, i) {
      var lab = el("label", { "class": "fbx-len" }, lengths);
      txt(el("span", {}, lab), name + " ");
      var n = el("input", { type: "number", min: "0.01", step: "any", "class": "fbx-a", "data-i": String(i),
                            "aria-label": "length " + name }, lab);
      var r = el("input", { type: "range", min: "0.1", max: "20", step: "0.01", "class": "fbx-a-slider",
                            "aria-label": "drag length " + name }, lab);
      lenInputs.push(n); lenSliders.push(r);
      var onLen = function (src) {
        return function () {
          var a = S.a.slice();
          a[i] = Number(src.value);
          setLinkage(a, src);
        };
      };
      n.addEventListener("change", onLen(n));
      r.addEventListener("input", onLen(r));
    });
    var pose = el("fieldset", { "class": "fbx-pose" }, controls);
    txt(el("legend", {}, pose), "Pose and input rate");
    var modes = el("span", { "class": "fbx-modes", role: "radiogroup", "aria-label": "assembly mode" }, pose);
    var radios = {};
    ["minus", "plus"].forEach(function (m) {
      var lab = el("label", {}, modes);
      radios[m] = el("input", { type: "radio", name: uid + "-mode", value: m }, lab);
      txt(lab, " " + m);
      radios[m].addEventListener("change", function () { if (radios[m].checked) { update({ mode: m }, true); } });
    });
    var sl = el("label", { "class": "fbx-slider-label" }, pose);
    txt(el("span", {}, sl), "\u03b8\u2081 ");
    var slider = el("input", { type: "range", min: "-180", max: "180", step: "0.1", "class": "fbx-slider",
                               "aria-label": "input angle theta1 in degrees, from -180 to 180" }, sl);
    var t1in = el("input", { type: "number", step: "any", min: "-180", max: "180", "class": "fbx-theta1-input",
                             "aria-label": "theta1 in degrees" }, sl);
    txt(sl, "\u00b0");
    slider.addEventListener("input", function () { update({ theta1: Number(slider.value) }, true, true); });
    t1in.addEventListener("change", function () { update({ theta1: num(t1in.value) }, true); });
    var rates = {};
    [["omega1", "\u03b8\u0307\u2081 (rad/s)"], ["alpha1", "\u03b8\u0308\u2081 (rad/s\u00b2)"]].forEach(function (p) {
      var lab = el("label", { "class": "fbx-rate" }, pose);
      txt(el("span", {}, lab), p[1] + " ");
      rates[p[0]] = el("input", { type: "number", step: "any", "aria-label": p[0] === "omega1" ?
        "input rate theta1 dot in rad/s" : "input acceleration theta1 double dot in rad/s^2" }, lab);
      rates[p[0]].addEventListener("change", function () {
        var o = {}; o[p[0]] = num(rates[p[0]].value); update(o, true);
      });
    });
    /* the coupler point (u, v) in the coupler's frame: origin P12, x axis towards P23 */
    var cpf = el("fieldset", { "class": "fbx-coupler" }, controls);
    txt(el("legend", {}, cpf), "Coupler point");
    var cpOnLab = el("label", { "class": "fbx-check" }, cpf);
    var cpOn = el("input", { type: "checkbox", "class": "fbx-cp-on" }, cpOnLab);
    txt(cpOnLab, " show a point and its curve");
    var cpIn = {};
    [["u", "u (along P\u2081\u2082P\u2082\u2083)", "coupler point u: along the coupler from P12 towards P23"],
     ["v", "v (to its left)", "coupler point v: to the left of the coupler"]].forEach(function (p) {
      var lab = el("label", { "class": "fbx-len" }, cpf);
      txt(el("span", {}, lab), p[1] + " ");
      cpIn[p[0]] = el("input", { type: "number", step: "any", "class": "fbx-cp-" + p[0], "aria-label": p[2] }, lab);
      cpIn[p[0]].addEventListener("change", function () {
        var c = pointOf([cpIn.u.value, cpIn.v.value]);
        if (c) { S.coupler = c; render(); } else { msg.textContent = "The coupler point needs two numbers u and v."; }
      });
    });
    var vecBoxes = {};
    [["showV", "velocity vector"], ["showA", "acceleration vector"]].forEach(function (p) {
      var lab = el("label", { "class": "fbx-check" }, cpf);
      vecBoxes[p[0]] = el("input", { type: "checkbox", "class": "fbx-" + p[0] }, lab);
      txt(lab, " " + p[1]);
      vecBoxes[p[0]].addEventListener("change", function () { S[p[0]] = vecBoxes[p[0]].checked; render(); });
    });
    cpOn.addEventListener("change", function () {
      S.coupler = cpOn.checked ? (pointOf([cpIn.u.value, cpIn.v.value]) || defaultPoint()) : null;
      render();
    });
    function defaultPoint() { return [+(S.a[1] / 2).toFixed(4), +(S.a[1] / 3).toFixed(4)]; }
    var actions = el("div", { "class": "fbx-actions" }, controls);
    var copyBtn = el("button", { type: "button", "class": "fbx-copy" }, actions);
    txt(copyBtn, "Copy the fourbar analyze command");
    var csvBtn = el("button", { type: "button", "class": "fbx-csv" }, actions);
    txt(csvBtn, "Export a sweep (CSV)");
    var svgBtn = el("button", { type: "button", "class": "fbx-svg" }, actions);
    txt(svgBtn, "Export the drawing (SVG)");
    var cmd = el("output", { "class": "fbx-command", "aria-live": "polite" }, actions);
    var msg = el("p", { "class": "fbx-message", role: "status", "aria-live": "polite" }, controls);

    /* ---- summary ---- */
    var summary = el("p", { "class": "fbx-summary" }, root);

    /* ---- drawing ---- */
    var view = el("svg", { "class": "fbx-view", viewBox: "0 0 " + W + " " + H, role: "img",
                           "aria-labelledby": uid + "-title", xmlns: NS }, root, true);
    txt(el("title", { id: uid + "-title" }, view, true), "The linkage to scale with its instant centres");
    var offList = el("p", { "class": "fbx-offview-list" }, root);
    var legend = el("div", { "class": "fbx-legend", role: "group", "aria-label": "Aronhold-Kennedy lines" }, root);
    var legendBtns = {};
    var highlighted = null;
    LINE_NAMES.forEach(function (name, k) {
      var b = el("button", { type: "button", "class": "fbx-legend-item fbx-kl" + k, "aria-pressed": "false",
                             "data-line": name }, legend);
      el("span", { "class": "fbx-swatch fbx-ks" + k, "aria-hidden": "true" }, b);
      txt(b, " " + name.replace(/P(\d)(\d)/g, function (m, i, j) { return "P" + sub(i) + sub(j); }));
      legendBtns[name] = b;
      var on = function () { highlight(name); };
      var off = function () { if (b.getAttribute("aria-pressed") !== "true") { highlight(null); } };
      b.addEventListener("mouseenter", on); b.addEventListener("focus", on);
      b.addEventListener("mouseleave", off); b.addEventListener("blur", off);
      b.addEventListener("click", function () {
        var p = b.getAttribute("aria-pressed") === "true";
        LINE_NAMES.forEach(function (n) { legendBtns[n].setAttribute("aria-pressed", "false"); });
        b.setAttribute("aria-pressed", p ? "false" : "true");
        highlight(p ? null : name);
      });
    });
    var axisKey = el("span", { "class": "fbx-legend-axis" }, legend);
    el("span", { "class": "fbx-swatch fbx-axis-swatch", "aria-hidden": "true" }, axisKey);
    txt(axisKey, " collineation axis P\u2081\u2083P\u2082\u2084");
    var curveKey = el("span", { "class": "fbx-legend-curve" }, legend);
    el("span", { "class": "fbx-swatch fbx-curve-swatch", "aria-hidden": "true" }, curveKey);
    txt(curveKey, " coupler curve of P (this mode; the other mode dotted)");

    /* ---- numbers ---- */
    var tables = el("div", { "class": "fbx-tables" }, root);
    var ratioTable = el("table", { "class": "fbx-ratios" }, tables);
    txt(el("caption", {}, ratioTable), "Signed velocity ratios \u03b8\u0307\u1d62/\u03b8\u0307\u2c7c (row i, column j)");
    var rhead = el("tr", {}, el("thead", {}, ratioTable));
    txt(el("th", { scope: "col" }, rhead), "i \\ j");
    for (var j = 1; j <= 4; j++) { txt(el("th", { scope: "col" }, rhead), String(j)); }
    var rbody = el("tbody", {}, ratioTable), ratioCells = {};
    for (var i = 1; i <= 4; i++) {
      var tr = el("tr", {}, rbody);
      txt(el("th", { scope: "row" }, tr), String(i));
      for (j = 1; j <= 4; j++) {
        var td = el("td", { "class": i === j ? "fbx-diag" : "fbx-ratio", "data-ratio": i + "/" + j }, tr);
        if (i === j) { txt(td, "1"); } else { ratioCells[i + "/" + j] = td; }
      }
    }
    var angTable = el("table", { "class": "fbx-angles" }, tables);
    txt(el("caption", {}, angTable), "Joint angles, rates and accelerations");
    var ahead = el("tr", {}, el("thead", {}, angTable));
    ["joint", "\u03b8 (\u00b0)", "\u03b8\u0307 (rad/s)", "\u03b8\u0308 (rad/s\u00b2)"].forEach(function (h) {
      txt(el("th", { scope: "col" }, ahead), h);
    });
    var abody = el("tbody", {}, angTable), angCells = [];
    for (i = 1; i <= 4; i++) {
      var ar = el("tr", {}, abody);
      txt(el("th", { scope: "row" }, ar), String(i));
      angCells.push([el("td", { "class": "fbx-theta", "data-joint": String(i) }, ar),
                     el("td", { "class": "fbx-omega", "data-joint": String(i) }, ar),
                     el("td", { "class": "fbx-alpha", "data-joint": String(i) }, ar)]);
    }
    var cpTable = el("table", { "class": "fbx-coupler-table" }, tables);
    var cpCaption = el("caption", {}, cpTable);
    var chead = el("tr", {}, el("thead", {}, cpTable));
    ["vector", "x", "y", "size"].forEach(function (h) { txt(el("th", { scope: "col" }, chead), h); });
    var cbody = el("tbody", {}, cpTable), cpCells = {};
    [["xy", "P"], ["v", "\u1e56 (/s)"], ["a", "P\u0308 (/s\u00b2)"]].forEach(function (r) {
      var tr2 = el("tr", {}, cbody);
      txt(el("th", { scope: "row" }, tr2), r[1]);
      cpCells[r[0]] = [0, 1, 2].map(function (c) {
        return el("td", { "class": "fbx-cp", "data-coupler": r[0] + (c < 2 ? "xy"[c] : "|") }, tr2);
      });
    });
    var flagsP = el("ul", { "class": "fbx-flags" }, root);

    /* ---- the whole motion ---- */
    var motion = el("div", { "class": "fbx-motion", role: "group", "aria-label": "the whole motion" }, root);
    var plot = el("svg", { "class": "fbx-plot", viewBox: "0 0 " + PW + " " + PH, role: "img",
                           "aria-labelledby": uid + "-ptitle", xmlns: NS }, motion, true);
    txt(el("title", { id: uid + "-ptitle" }, plot, true), "The ratio theta4 dot / theta1 dot against theta1, with its extremes");
    var jumps = el("div", { "class": "fbx-jumps", role: "group", "aria-label": "jump to an extreme pose" }, motion);

    /* ---- state ---- */
    var st = null, raw = null;

    function setLinkage(a, src) {
      try { K.grashof(a); } catch (e) { msg.textContent = e.message; return; }
      msg.textContent = "";
      S.a = a;
      cache = {};
      var rom = K.range(a);
      if (!inRange(S.theta1, rom)) { S.theta1 = nearest(S.theta1, rom); }
      render(src);
    }

    function inRange(t, rom) {
      if (rom === null) { return true; }
      return rom.some(function (r) { return (r[0] <= t && t <= r[1]) || (r[0] <= t + 360 && t + 360 <= r[1]) ||
                                            (r[0] <= t - 360 && t - 360 <= r[1]); });
    }
    function nearest(t, rom) {
      var best = t, bd = Infinity;
      rom.forEach(function (r) {
        [r[0], r[1]].forEach(function (e) {
          var d = Math.abs(half(t - e));
          if (d < bd) { bd = d; best = e; }
        });
      });
      return best;
    }

    /* Follow the circuit: dragging theta1 past the end of a rocker's range (a dead centre) stops
     * there and passes to the other assembly mode, as the motion itself does; never a silent
     * jump to the other branch. */
    function update(o, user, dragging) {
      var rom = K.range(S.a);
      if (o.mode !== undefined) { S.mode = o.mode; }
      if (o.omega1 !== undefined && isFinite(o.omega1)) { S.omega1 = o.omega1; }
      if (o.alpha1 !== undefined && isFinite(o.alpha1)) { S.alpha1 = o.alpha1; }
      if (o.theta1 !== undefined && isFinite(o.theta1)) {
        var t = o.theta1;
        if (!inRange(t, rom)) {
          var end = nearest(t, rom);
          if (dragging && Math.abs(half(S.theta1 - end)) < 1e-9) {
            S.mode = S.mode === "minus" ? "plus" : "minus";
            msg.textContent = "Dead centre at \u03b8\u2081 = " + fmt(half(end), 4) +
              "\u00b0: the motion continues in mode " + S.mode + ".";
          } else {
            msg.textContent = "\u03b8\u2081 = " + fmt(half(t), 4) + "\u00b0 is outside the range of motion: held at its end.";
          }
          t = end;
        } else if (user) { msg.textContent = ""; }
        S.theta1 = t;
      }
      render();
    }

    function compute() {
      var o = { a: S.a, theta1: S.theta1, mode: S.mode, omega1: S.omega1, alpha1: S.alpha1 };
      if (S.coupler) { o.coupler = S.coupler; }
      st = K.analyze(o);
      raw = K._solve(o);
    }

    function sweepOf(mode) {
      var key = mode;
      if (cache[key]) { return cache[key]; }
      var rom = K.range(S.a) || [[-180, 180]];
      var pts = [];
      rom.forEach(function (r, ri) {
        var n = Math.max(40, Math.round(360 * (r[1] - r[0]) / 360));
        for (var k = 0; k <= n; k++) {
          var t = r[0] + (r[1] - r[0]) * k / n;
          if (rom.length && (k === 0 || k === n) && K.range(S.a) !== null) {
            t = r[0] + (r[1] - r[0]) * (k === 0 ? 1e-6 : 1 - 1e-6);
          }
          try {
            var s = K._solve({ a: S.a, theta1: t, mode: mode });
            pts.push({ t: t, r: s.ratios === null ? NaN : s.ratios["4/1"], seg: ri });
          } catch (e) { /* outside: skip */ }
        }
      });
      cache[key] = pts;
      return pts;
    }

    /* the coupler curve over the whole motion (every mode and range interval), drawn as it is */
    function curveNow() {
      if (!S.coupler) { return null; }
      var key = "curve|" + S.coupler.join(",");
      if (!cache[key]) {
        try { cache[key] = K.couplerCurve(S.a, S.coupler, 720); } catch (e) { msg.textContent = e.message; cache[key] = { uv: S.coupler, branches: [] }; }
      }
      return cache[key];
    }

    function extremaNow() {
      /* the poses do not depend on the input rate: found once at 1 rad/s, values scaled */
      if (!cache.ex) { cache.ex = K.extrema(S.a, 1); }
      return cache.ex;
    }

    /* ---- drawing ---- */
    var box, k;
    function frame() {
      var a = S.a;
      var x0 = Math.min(-a[0], a[3] - a[2]), x1 = Math.max(a[0], a[3] + a[2]);
      var y1 = Math.max(a[0], a[2]), y0 = -y1;
      var cv = curveNow();
      if (cv) {  /* the whole coupler curve in view */
        cv.branches.forEach(function (b) {
          b.points.forEach(function (p) {
            x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]);
          });
        });
      }
      var pad = 0.12 * Math.max(x1 - x0, y1 - y0);
      box = [x0 - pad, y0 - pad, x1 + pad, y1 + pad];
      k = Math.min(W / (box[2] - box[0]), H / (box[3] - box[1]));
      var ox = (W - k * (box[2] - box[0])) / 2, oy = (H - k * (box[3] - box[1])) / 2;
      box.ox = ox; box.oy = oy;
    }
    function X(x) { return box.ox + (x - box[0]) * k; }
    function Y(y) { return box.oy + (box[3] - y) * k; }
    function inView(p) { return p && X(p[0]) >= 4 && X(p[0]) <= W - 4 && Y(p[1]) >= 4 && Y(p[1]) <= H - 4; }

    /* the segment of the line through (px, py) with direction (dx, dy) inside the view */
    function clip(px, py, dx, dy) {
      var ts = [];
      var x0 = box[0] - box.ox / k, x1 = box[0] + (W - box.ox) / k;
      var y1 = box[3] + box.oy / k, y0 = box[3] - (H - box.oy) / k;
      if (Math.abs(dx) > 1e-15) { ts.push((x0 - px) / dx, (x1 - px) / dx); }
      if (Math.abs(dy) > 1e-15) { ts.push((y0 - py) / dy, (y1 - py) / dy); }
      var pts = ts.map(function (t) { return [px + t * dx, py + t * dy]; }).filter(function (p) {
        return p[0] >= x0 - 1e-9 && p[0] <= x1 + 1e-9 && p[1] >= y0 - 1e-9 && p[1] <= y1 + 1e-9;
      });
      if (pts.length < 2) { return null; }
      pts.sort(function (p, q) { return (p[0] - q[0]) * dx + (p[1] - q[1]) * dy; });
      return [pts[0], pts[pts.length - 1]];
    }
    function line(g, seg, cls) {
      if (!seg) { return null; }
      return el("line", { x1: X(seg[0][0]).toFixed(2), y1: Y(seg[0][1]).toFixed(2), x2: X(seg[1][0]).toFixed(2),
                          y2: Y(seg[1][1]).toFixed(2), "class": cls }, g, true);
    }

    function highlight(name) {
      highlighted = name;
      view.querySelectorAll(".fbx-kennedy").forEach(function (e) {
        e.classList.toggle("fbx-hl", e.getAttribute("data-line") === name);
      });
    }

    function place(labels, obstacles) {
      /* greedy: each label takes the first of 12 positions around its point that overlaps no
       * label placed before it, no joint marker and stays inside the view */
      var placed = [];
      var cand = [];
      for (var r = 0; r < 3; r++) {
        for (var q = 0; q < 8; q++) {
          var ang = Math.PI / 4 * q + (r % 2) * Math.PI / 8;
          cand.push([Math.cos(ang) * (12 + 9 * r), Math.sin(ang) * (12 + 9 * r)]);
        }
      }
      labels.forEach(function (lb) {
        var w = 7.2 * lb.text.length + 4, h = 15, best = null, bestCost = Infinity;
        cand.forEach(function (c) {
          var cx = lb.x + c[0], cy = lb.y + c[1];
          var bx = c[0] >= 0 ? cx : cx - w;
          if (Math.abs(c[0]) < 4) { bx = cx - w / 2; }
          var by = cy - h / 2;
          var b = [bx, by, bx + w, by + h];
          var cost = 0;
          if (b[0] < 0 || b[2] > W || b[1] < 0 || b[3] > H) { cost += 100; }
          placed.concat(obstacles).forEach(function (o) {
            var ox = Math.min(b[2], o[2]) - Math.max(b[0], o[0]), oy = Math.min(b[3], o[3]) - Math.max(b[1], o[1]);
            if (ox > 0 && oy > 0) { cost += 10 + ox * oy; }
          });
          cost += Math.hypot(c[0], c[1]) / 100;
          if (cost < bestCost) { bestCost = cost; best = b; }
        });
        placed.push(best);
        lb.box = best;
      });
      return labels;
    }

    function draw() {
      frame();
      while (view.lastChild && view.lastChild.nodeName !== "title") { view.removeChild(view.lastChild); }
      var icv = st.icv, hom = raw.hom, sz = raw.size;
      var g = el("g", {}, view, true);
      el("line", { x1: X(0), y1: Y(0), x2: X(S.a[3]), y2: Y(0), "class": "fbx-ground" }, g, true);
      /* the Aronhold-Kennedy lines: through their two joints (always finite) */
      LINE_NAMES.forEach(function (name, kk) {
        var pts = K.constants.KENNEDY_LINES[name][0];
        var p = icv[pts[1]], q = icv[pts[2]];
        var seg = clip(p[0], p[1], q[0] - p[0], q[1] - p[1]);
        var ln = line(g, seg, "fbx-kennedy fbx-k" + kk + (highlighted === name ? " fbx-hl" : ""));
        if (ln) { ln.setAttribute("data-line", name); }
      });
      var ax = st.collineation_axis;
      if (ax) { line(g, clip(ax.point[0], ax.point[1], ax.direction[0], ax.direction[1]), "fbx-axis"); }
      var B = icv.P12, C = icv.P23, cp = st.coupler;
      var cv = curveNow();
      if (cv) {  /* the curve in both modes: the view's mode solid, the other dashed */
        ["plus", "minus"].sort(function (m) { return m === S.mode ? 1 : -1; }).forEach(function (m) {
          var d = "";
          cv.branches.forEach(function (b) {
            if (b.mode !== m) { return; }
            b.points.forEach(function (p, i) { d += (i ? "L" : "M") + X(p[0]).toFixed(2) + " " + Y(p[1]).toFixed(2) + " "; });
          });
          if (d) {
            el("path", { d: d, "class": "fbx-coupler-curve" + (m === S.mode ? "" : " fbx-other-mode"), "data-mode": m }, g, true);
          }
        });
      }
      if (cp) {  /* the coupler as a rigid triangle P12, P23, P */
        el("path", { d: "M" + X(B[0]).toFixed(2) + " " + Y(B[1]).toFixed(2) + " L" + X(C[0]).toFixed(2) + " " +
                     Y(C[1]).toFixed(2) + " L" + X(cp.xy[0]).toFixed(2) + " " + Y(cp.xy[1]).toFixed(2) + " Z",
                     "class": "fbx-coupler-body" }, g, true);
      }
      el("line", { x1: X(0), y1: Y(0), x2: X(B[0]), y2: Y(B[1]), "class": "fbx-link fbx-a1" }, g, true);
      el("line", { x1: X(B[0]), y1: Y(B[1]), x2: X(C[0]), y2: Y(C[1]), "class": "fbx-link fbx-a2" }, g, true);
      el("line", { x1: X(S.a[3]), y1: Y(0), x2: X(C[0]), y2: Y(C[1]), "class": "fbx-link fbx-a3" }, g, true);
      var labels = [], obstacles = [], off = [];
      if (cp) {
        var cg = el("g", { "class": "fbx-coupler-mark" }, view, true);
        var px = X(cp.xy[0]), py = Y(cp.xy[1]);
        [["showV", "v", "fbx-vel", S.omega1 !== 0 ? 0.5 / Math.abs(S.omega1) : 0],
         ["showA", "a", "fbx-acc", 0.25 / Math.max(S.omega1 * S.omega1 + Math.abs(S.alpha1), 1e-300)]].forEach(function (q) {
          var w = cp[q[1]];
          if (!S[q[0]] || w[0] === null || w[1] === null || !(Math.hypot(w[0], w[1]) > 0)) { return; }
          var ex = X(cp.xy[0] + w[0] * q[3]), ey = Y(cp.xy[1] + w[1] * q[3]);
          el("line", { x1: px.toFixed(2), y1: py.toFixed(2), x2: ex.toFixed(2), y2: ey.toFixed(2), "class": "fbx-vector " + q[2] }, cg, true);
          var ang = Math.atan2(ey - py, ex - px) * 180 / Math.PI;
          el("path", { d: "M 0 0 L -9 -4.5 L -9 4.5 Z", transform: "translate(" + ex.toFixed(2) + " " + ey.toFixed(2) +
                       ") rotate(" + ang.toFixed(2) + ")", "class": "fbx-vector-head " + q[2] }, cg, true);
        });
        el("circle", { cx: px.toFixed(2), cy: py.toFixed(2), r: 5, "class": "fbx-coupler-point" }, cg, true);
        if (inView(cp.xy)) {
          obstacles.push([px - 6, py - 6, px + 6, py + 6]);
          labels.push({ name: "P", text: "P", x: px, y: py, g: cg });
        } else {
          off.push("the coupler point P = (" + fmt(cp.xy[0], 4) + ", " + fmt(cp.xy[1], 4) + ")");
        }
      }
      K.constants.ICV_NAMES.forEach(function (name) {
        var p = icv[name];
        var label = "P" + sub(name.slice(1));
        if (p && inView(p)) {
          var cg = el("g", { "class": "fbx-centre" + (name === "P13" || name === "P24" ? " fbx-secondary" : ""),
                             "data-centre": name }, view, true);
          el("circle", { cx: X(p[0]).toFixed(2), cy: Y(p[1]).toFixed(2), r: name === "P12" ? 7 : 4.5,
                         "class": name === "P12" ? "fbx-handle" : "" }, cg, true);
          obstacles.push([X(p[0]) - 5, Y(p[1]) - 5, X(p[0]) + 5, Y(p[1]) + 5]);
          labels.push({ name: name, text: label, x: X(p[0]), y: Y(p[1]), g: cg });
        } else {
          /* an edge marker pointing at the centre (or along its direction at infinity) */
          var h = hom[name], dx, dy;
          if (h[2] === 0) { dx = h[0]; dy = h[1]; } else { dx = p[0] - (box[0] + box[2]) / 2; dy = p[1] - (box[1] + box[3]) / 2; }
          var n = Math.hypot(dx, dy) || 1;
          var ux = dx / n, uy = -dy / n;
          var s = Math.min(Math.abs((W / 2 - 14) / (ux || 1e-12)), Math.abs((H / 2 - 14) / (uy || 1e-12)));
          var mx = W / 2 + ux * s, my = H / 2 + uy * s;
          var og = el("g", { "class": "fbx-centre fbx-offview", "data-centre": name }, view, true);
          var ang = Math.atan2(uy, ux) * 180 / Math.PI;
          el("path", { d: "M 8 0 L -5 -6 L -5 6 Z", transform: "translate(" + mx.toFixed(2) + " " + my.toFixed(2) +
                       ") rotate(" + ang.toFixed(2) + ")", "class": "fbx-edge-marker" }, og, true);
          var where = h[2] === 0 ? "at \u221e" : "(" + fmt(p[0], 2) + ", " + fmt(p[1], 2) + ")";
          obstacles.push([mx - 7, my - 7, mx + 7, my + 7]);
          labels.push({ name: name, text: label + " " + where, x: mx, y: my, g: og });
          off.push(label + (h[2] === 0 ? " is at infinity (direction " + fmt(dx / n, 3) + ", " + fmt(dy / n, 3) + ")" :
                            " = (" + fmt(p[0], 4) + ", " + fmt(p[1], 4) + ")"));
        }
      });
      place(labels, obstacles).forEach(function (lb) {
        var t = el("text", { x: (lb.box[0] + 2).toFixed(2), y: (lb.box[3] - 3.5).toFixed(2), "class": "fbx-label" }, lb.g, true);
        txt(t, lb.text);
      });
      offList.textContent = off.length ? "Outside the view: " + off.join("; ") + "." : "";
      void sz;
    }

    /* the plot is redrawn only when the linkage, the mode or the rate changes; a new theta1
     * only moves its marker (dragging redraws the linkage, not the whole motion) */
    var plotKey = null, nowLine = null, plotX = null;
    function drawPlot() {
      var key = S.a.join(",") + "|" + S.mode + "|" + S.omega1;
      if (key === plotKey && nowLine) {
        nowLine.setAttribute("x1", plotX(S.theta1)); nowLine.setAttribute("x2", plotX(S.theta1));
        return;
      }
      plotKey = key; nowLine = null;
      while (plot.lastChild && plot.lastChild.nodeName !== "title") { plot.removeChild(plot.lastChild); }
      var pts = sweepOf(S.mode), ex = extremaNow();
      var finiteR = pts.map(function (p) { return p.r; }).filter(isFinite).sort(function (a, b) { return a - b; });
      if (!finiteR.length) { return; }
      var lo = finiteR[Math.floor(finiteR.length * 0.03)], hi = finiteR[Math.ceil(finiteR.length * 0.97) - 1];
      var mx = ex.modes.filter(function (m) { return m.mode === S.mode; })[0];
      mx.ratio_extrema.forEach(function (e) { lo = Math.min(lo, e.ratio); hi = Math.max(hi, e.ratio); });
      lo = Math.min(lo, 1); hi = Math.max(hi, 1);
      if (hi - lo < 1e-9) { hi = lo + 1; }
      var padY = 0.08 * (hi - lo); lo -= padY; hi += padY;
      var L = 46, R = PW - 8, T = 8, Bm = PH - 28;
      var tx = function (t) { return L + (half(t) + 180) / 360 * (R - L); };
      var ty = function (r) { return T + (hi - Math.max(lo, Math.min(hi, r))) / (hi - lo) * (Bm - T); };
      var g = el("g", {}, plot, true);
      el("rect", { x: L, y: T, width: R - L, height: Bm - T, "class": "fbx-plot-frame" }, g, true);
      [-180, -90, 0, 90, 180].forEach(function (t) {
        el("line", { x1: tx(t), y1: Bm, x2: tx(t), y2: Bm + 4, "class": "fbx-tick" }, g, true);
        txt(el("text", { x: tx(t), y: Bm + 17, "text-anchor": "middle", "class": "fbx-tick-label" }, g, true),
            (t < 0 ? MINUS + (-t) : String(t)) + "\u00b0");
      });
      [lo + padY, 1, hi - padY].forEach(function (r) {
        txt(el("text", { x: L - 4, y: ty(r) + 4, "text-anchor": "end", "class": "fbx-tick-label" }, g, true), fmt(r, 2));
      });
      el("line", { x1: L, y1: ty(1), x2: R, y2: ty(1), "class": "fbx-unit-line" }, g, true);
      var d = "", prev = null;
      pts.forEach(function (p) {
        if (!isFinite(p.r)) { prev = null; return; }
        var cmdc = (prev === null || prev.seg !== p.seg || Math.abs(half(p.t) - half(prev.t)) > 30) ? "M" : "L";
        d += cmdc + tx(p.t).toFixed(1) + " " + ty(p.r).toFixed(1) + " ";
        prev = p;
      });
      el("path", { d: d, "class": "fbx-curve" }, g, true);
      var marks = [];
      mx.ratio_extrema.forEach(function (e) { marks.push({ t: e.theta1, r: e.ratio, kind: "ratio-" + e.kind,
        text: "\u03b8\u0307\u2084/\u03b8\u0307\u2081 " + e.kind + " " + fmt(e.ratio, 4) }); });
      mx.unit_ratio.forEach(function (e) { marks.push({ t: e.theta1, r: 1, kind: "unit-ratio",
        text: "\u03b8\u0307\u2084/\u03b8\u0307\u2081 = 1" }); });
      mx.alpha4_extrema.forEach(function (e) {
        marks.push({ t: e.theta1, r: e.omega4, kind: "alpha4-" + e.kind,
                     text: "\u03b8\u0308\u2084 " + e.kind + " " + fmt(e.alpha4 * S.omega1 * S.omega1, 4) +
                       " rad/s\u00b2" });
      });
      marks.sort(function (p, q) { return p.t - q.t; });
      marks.forEach(function (m) {
        var x = tx(m.t), y = ty(m.r);
        var shape = m.kind.indexOf("ratio-") === 0 ? "M " + (x - 5) + " " + y + " a 5 5 0 1 0 10 0 a 5 5 0 1 0 -10 0" :
          m.kind === "unit-ratio" ? "M " + (x - 4) + " " + (y - 4) + " h 8 v 8 h -8 Z" :
          "M " + x + " " + (y - 6) + " l 6 6 l -6 6 l -6 -6 Z";
        el("path", { d: shape, "class": "fbx-mark fbx-mark-" + m.kind }, g, true);
      });
      nowLine = el("line", { x1: tx(S.theta1), y1: T, x2: tx(S.theta1), y2: Bm, "class": "fbx-now" }, g, true);
      plotX = tx;
      txt(el("text", { x: L + 4, y: T + 13, "class": "fbx-tick-label" }, g, true),
          "\u03b8\u0307\u2084/\u03b8\u0307\u2081 against \u03b8\u2081, mode " + S.mode +
          " (\u25cb extreme ratio, \u25a1 unit ratio, \u25c7 extreme \u03b8\u0308\u2084)");
      /* jump buttons, sorted by angle */
      jumps.innerHTML = "";
      marks.forEach(function (m) {
        var b = el("button", { type: "button", "class": "fbx-jump", "data-theta1": String(m.t), "data-kind": m.kind }, jumps);
        txt(b, "\u03b8\u2081 = " + fmt(m.t, 4) + "\u00b0: " + m.text);
        b.addEventListener("click", function () { update({ theta1: m.t }, true); });
      });
      plot.onclick = function (ev) {
        var rect = plot.getBoundingClientRect();
        var x = (ev.clientX - rect.left) / rect.width * PW;
        if (x >= L && x <= R) { update({ theta1: half((x - L) / (R - L) * 360 - 180) }, true); }
      };
    }

    function fillTables() {
      K.constants.PAIRS.forEach(function (p) {
        var key = p[0] + "/" + p[1];
        ratioCells[key].textContent = raw.ratios === null ? "undefined" : fmt(raw.ratios[key], 4);
      });
      for (var i = 0; i < 4; i++) {
        angCells[i][0].textContent = fmt(half(st.theta[String(i + 1)]), 4);
        angCells[i][1].textContent = fmt(raw.om[i], 4);
        angCells[i][2].textContent = fmt(raw.acc[i], 4);
      }
      var cp = st.coupler;
      cpTable.hidden = !cp;
      if (cp) {
        cpCaption.textContent = "Coupler point P at (u, v) = (" + String(cp.uv[0]).replace("-", MINUS) + ", " +
          String(cp.uv[1]).replace("-", MINUS) + ")";
        ["xy", "v", "a"].forEach(function (k) {
          var w = cp[k], ok = w[0] !== null && w[1] !== null;
          cpCells[k][0].textContent = ok ? fmt(w[0], 4) : "undefined";
          cpCells[k][1].textContent = ok ? fmt(w[1], 4) : "undefined";
          cpCells[k][2].textContent = ok ? fmt(Math.hypot(w[0], w[1]), 4) : "undefined";
        });
      }
      flagsP.innerHTML = "";
      st.flags.forEach(function (f) { txt(el("li", {}, flagsP), f + ": " + K.FLAG_DOC[f]); });
    }

    function command() {
      var a = S.a.map(function (x) { return String(x); }).join(" ");
      return "fourbar analyze " + a + " --theta1 " + S.theta1 + " --mode " + S.mode +
        " --omega1 " + S.omega1 + " --alpha1 " + S.alpha1 +
        (S.coupler ? " --coupler " + S.coupler[0] + " " + S.coupler[1] : "");
    }

    function render(src) {
      try { compute(); } catch (e) {
        msg.textContent = e.message;
        if (e.kind === "out-of-range" && e.range) { S.theta1 = nearest(S.theta1, e.range); compute(); }
        else { throw e; }
      }
      var rom = K.range(S.a);
      summary.textContent = "a = (" + S.a.join(", ") + "): " + st.grashof + "; \u03b8\u2081 " +
        (rom === null ? "turns fully" : "moves in " + rom.map(function (r) {
          return "[" + fmt(r[0], 4) + "\u00b0, " + fmt(r[1], 4) + "\u00b0]";
        }).join(" and ")) + "; mode " + S.mode + ".";
      S.a.forEach(function (v, i) {
        if (lenInputs[i] !== src && document.activeElement !== lenInputs[i]) { lenInputs[i].value = String(v); }
        if (lenSliders[i] !== src) { lenSliders[i].value = String(v); }
      });
      radios[S.mode].checked = true;
      slider.value = String(half(S.theta1));
      slider.setAttribute("aria-valuetext", fmt(half(S.theta1), 4) + " degrees");
      if (document.activeElement !== t1in) { t1in.value = String(+half(S.theta1).toFixed(6)); }
      rates.omega1.value = String(S.omega1);
      rates.alpha1.value = String(S.alpha1);
      cpOn.checked = !!S.coupler;
      curveKey.hidden = !S.coupler;
      var shown = S.coupler || defaultPoint();
      ["u", "v"].forEach(function (k, i) { if (document.activeElement !== cpIn[k]) { cpIn[k].value = String(shown[i]); } });
      vecBoxes.showV.checked = S.showV; vecBoxes.showA.checked = S.showA;
      vecBoxes.showV.disabled = vecBoxes.showA.disabled = !S.coupler;
      cmd.textContent = command();
      draw();
      fillTables();
      if (!deferPlot) { drawPlot(); }
      root.setAttribute("data-state-mode", S.mode);
      root.setAttribute("data-state-theta1", String(S.theta1));
      if (primary && history.replaceState) { clearTimeout(urlTimer); urlTimer = setTimeout(writeUrl, 150); }
    }
    var urlTimer = null;
    function writeUrl() {  /* the view in the address, so that a link reproduces it */
      clearTimeout(urlTimer);
      var qs = "?a=" + S.a.join(",") + "&theta1=" + S.theta1 + "&mode=" + S.mode +
        (S.omega1 !== 1 ? "&omega1=" + S.omega1 : "") + (S.alpha1 !== 0 ? "&alpha1=" + S.alpha1 : "") +
        (S.coupler ? "&coupler=" + S.coupler.join(",") : "");
      try { history.replaceState(null, "", qs + location.hash); } catch (e) { /* some file:// */ }
    }

    /* ---- drag the input joint P12 on the drawing ---- */
    var dragging = false;
    function pointerAngle(ev) {
      /* the screen point in the drawing's own coordinates (the SVG may be letterboxed) */
      var pt = view.createSVGPoint();
      pt.x = ev.clientX; pt.y = ev.clientY;
      var q = pt.matrixTransform(view.getScreenCTM().inverse());
      var x = box[0] + (q.x - box.ox) / k, y = box[3] - (q.y - box.oy) / k;
      return Math.atan2(y, x) * 180 / Math.PI;
    }
    view.addEventListener("pointerdown", function (ev) {
      if (!ev.target.classList || !ev.target.classList.contains("fbx-handle")) { return; }
      dragging = true;
      view.setPointerCapture(ev.pointerId);
      ev.preventDefault();
    });
    view.addEventListener("pointermove", function (ev) {
      if (dragging) { update({ theta1: pointerAngle(ev) }, true, true); }
    });
    view.addEventListener("pointerup", function () { dragging = false; });
    view.addEventListener("pointercancel", function () { dragging = false; });

    /* ---- exports ---- */
    function download(name, type, text) {
      var url = URL.createObjectURL(new Blob([text], { type: type }));
      var link = el("a", { href: url, download: name }, document.body);
      link.click();
      document.body.removeChild(link);
      setTimeout(function () { URL.revokeObjectURL(url); }, 1000);
    }
    function csv() {
      var rom = K.range(S.a) || [[-180, 180]];
      var head = ["theta1_deg", "theta2_deg", "theta3_deg", "theta4_deg"];
      K.constants.PAIRS.forEach(function (p) { head.push("ratio_" + p[0] + "_" + p[1]); });
      [1, 2, 3, 4].forEach(function (i) { head.push("theta" + i + "_dot"); });
      [1, 2, 3, 4].forEach(function (i) { head.push("theta" + i + "_ddot"); });
      if (S.coupler) { head.push("coupler_x", "coupler_y", "coupler_vx", "coupler_vy", "coupler_ax", "coupler_ay"); }
      var rows = [head.join(",")], seen = {};
      rom.forEach(function (r) {
        for (var t = Math.ceil(r[0]); t <= Math.floor(r[1]); t++) {
          if (seen[half(t)]) { continue; }  /* -180 and 180 are one pose */
          seen[half(t)] = true;
          try {
            var s = K.analyze({ a: S.a, theta1: half(t), mode: S.mode, omega1: S.omega1, alpha1: S.alpha1,
                                coupler: S.coupler });
            var row = [half(t), s.theta["2"], s.theta["3"], s.theta["4"]];
            K.constants.PAIRS.forEach(function (p) { row.push(s.ratios[p[0] + "/" + p[1]]); });
            ["1", "2", "3", "4"].forEach(function (i) { row.push(s.omega[i]); });
            ["1", "2", "3", "4"].forEach(function (i) { row.push(s.alpha[i]); });
            if (s.coupler) { row.push(s.coupler.xy[0], s.coupler.xy[1], s.coupler.v[0], s.coupler.v[1], s.coupler.a[0], s.coupler.a[1]); }
            rows.push(row.map(function (v) { return v === null ? "" : String(v); }).join(","));
          } catch (e) { /* a pose the chain cannot reach */ }
        }
      });
      return rows.join("\n") + "\n";
    }
    function svgText() {
      var clone = view.cloneNode(true);
      var style = el("style", {}, null, true);
      style.textContent = "line{stroke:#333;stroke-linecap:round}.fbx-link{stroke-width:4px}.fbx-a1{stroke:#2f6db0}" +
        ".fbx-a2{stroke:#2e7d43}.fbx-a3{stroke:#b35a16}.fbx-k0{stroke:#7d4fb3}.fbx-k1{stroke:#17777a}" +
        ".fbx-k2{stroke:#8a6c0e}.fbx-k3{stroke:#b8324a}.fbx-axis{stroke-dasharray:7 4}.fbx-ground{stroke-dasharray:5 4}" +
        "circle{fill:#fff;stroke:#222}.fbx-secondary circle{fill:#222}text{font:13px sans-serif;fill:#222}path{fill:#555}" +
        ".fbx-coupler-curve{fill:none;stroke:#222;stroke-width:1.5px}.fbx-other-mode{stroke:#888;stroke-dasharray:2 3}.fbx-coupler-body{fill:#2e7d43;fill-opacity:.15;stroke:none}" +
        ".fbx-coupler-point{fill:#b8324a}.fbx-vel{stroke:#2f6db0;fill:#2f6db0}.fbx-acc{stroke:#8a6c0e;fill:#8a6c0e}";
      clone.insertBefore(style, clone.firstChild);
      return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(clone) + "\n";
    }
    copyBtn.addEventListener("click", function () {
      var c = command();
      var done = function () { msg.textContent = "Copied: " + c; };
      if (navigator.clipboard && navigator.clipboard.writeText) {
        navigator.clipboard.writeText(c).then(done, function () { msg.textContent = "Select and copy: " + c; });
      } else { msg.textContent = "Select and copy: " + c; }
    });
    csvBtn.addEventListener("click", function () {
      download("fourbar-" + S.a.join("-") + "-" + S.mode + ".csv", "text/csv", csv());
    });
    svgBtn.addEventListener("click", function () {
      download("fourbar-" + S.a.join("-") + ".svg", "image/svg+xml", svgText());
    });

    /* the first drawing at once; the whole motion (its extrema) after the page has loaded, so
     * that a page with several explorers (the course pack) is not held up */
    var deferPlot = true;
    render();
    setTimeout(function () {
      deferPlot = false;
      drawPlot();
      root.setAttribute("data-fbx-ready", "yes");
      if (primary && window.performance && performance.mark) { performance.mark("fbx-ready"); }
    }, 0);

    return {
      state: function () {
        return K.analyze({ a: S.a, theta1: S.theta1, mode: S.mode, omega1: S.omega1, alpha1: S.alpha1, coupler: S.coupler });
      },
      set: function (o) {
        if (o.a !== undefined) {
          K.grashof(o.a);
          var a = o.a.map(Number);
          if (a.join(",") !== S.a.join(",")) { cache = {}; }
          S.a = a;
        }
        if (o.mode !== undefined) { S.mode = o.mode; }
        if (o.omega1 !== undefined) { S.omega1 = Number(o.omega1); }
        if (o.alpha1 !== undefined) { S.alpha1 = Number(o.alpha1); }
        if (o.theta1 !== undefined) { S.theta1 = Number(o.theta1); }
        if (o.coupler !== undefined) {
          if (o.coupler !== null && !pointOf(o.coupler)) { throw new Error("coupler must be [u, v] or null"); }
          S.coupler = pointOf(o.coupler);
        }
        if (o.showV !== undefined) { S.showV = !!o.showV; }
        if (o.showA !== undefined) { S.showA = !!o.showA; }
        var rom = K.range(S.a);
        if (o.theta1 === undefined && !inRange(S.theta1, rom)) {  /* new lengths: the middle of a range */
          S.theta1 = 0.5 * (rom[0][0] + rom[0][1]);
        }
        var s = K.analyze({ a: S.a, theta1: S.theta1, mode: S.mode, omega1: S.omega1, alpha1: S.alpha1,
                            coupler: S.coupler });
        if (!o.noRender) { render(); if (primary) { writeUrl(); } }
        return s;
      },
      extrema: function () { return K.extrema(S.a, S.omega1 || 1); },
      couplerCurve: function () { var c = curveNow(); return c ? JSON.parse(JSON.stringify(c)) : null; },
      csv: csv,
      svg: svgText,
      command: command
    };
  }

  // The full-page explorer is drawn at once. One in a lecture is drawn when the reader comes
  // within a screen of it, or focuses it, or a script asks for window.fourbarExplorer: drawing
  // means solving the linkage over its whole motion, and doing that for a figure below the
  // first screen held a phone's main thread at load (Lighthouse's total blocking time).
  function init() {
    var K = window.FourbarKernel;
    var roots = document.querySelectorAll(".fourbar-explorer:not([data-fbx-ready])");
    if (!K || !roots.length) { return; }
    var page = !!document.querySelector(".fbx-page-marker");
    var apis = [], first = null;
    var start = function (root, n) {
      if (!apis[n]) {
        apis[n] = mount(root, K, page && n === 0);
        if (first === null) { first = apis[n]; }
      }
      return apis[n];
    };
    Object.defineProperty(window, "fourbarExplorer", {
      configurable: true,
      get: function () { return first || start(roots[0], 0); },
      set: function (api) { first = api; }
    });
    var io = "IntersectionObserver" in window ? new IntersectionObserver(function (entries) {
      entries.forEach(function (e) {
        if (!e.isIntersecting) { return; }
        io.unobserve(e.target);
        start(e.target, Array.prototype.indexOf.call(roots, e.target));
      });
    }, { rootMargin: "100% 0px" }) : null;
    roots.forEach(function (root, n) {
      if ((page && n === 0) || !io) { start(root, n); return; }
      io.observe(root);
      root.addEventListener("focusin", function () { start(root, n); });
    });
  }

  if (window.document$ && typeof window.document$.subscribe === "function") {
    window.document$.subscribe(init);
  } else if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", init);
  } else {
    init();
  }
})();

/* fourbar explorer: draws a planar 4R linkage, its six instant centres, the four
 * Aronhold-Kennedy lines and the collineation axis, and shows the six signed velocity ratios.
 *
 * All kinematics come from the Python package at build time (fourbar.content.explorer.data,
 * format "fourbar-explorer/1"); this script only draws the samples and, while animating,
 * interpolates between neighbouring samples. At rest the slider sits on a sample, so every
 * number shown is the package's.
 *
 * Markup: <div class="fourbar-explorer" data-src="linkage.json"
 *              [data-theta1="45"] [data-mode="minus"] [data-autoplay]></div>
 * or the JSON inline: <script type="application/json"> inside the div (then no data-src).
 * No framework, no other host; works with Material's instant navigation (document$).
 */
(function () {
  "use strict";

  var NS = "http://www.w3.org/2000/svg";
  var MINUS = "\u2212";
  var SUB = { "1": "\u2081", "2": "\u2082", "3": "\u2083", "4": "\u2084" };
  var SPEED = 40; /* degrees of theta1 per second while playing */

  function sub(s) {
    return String(s).replace(/[1-4]/g, function (c) { return SUB[c]; });
  }
  function ratioLabel(key) {
    var p = key.split("/");
    return "\u03b8" + sub(p[0]) + "\u2032/\u03b8" + sub(p[1]) + "\u2032";
  }
  function fmt(v, nd) {
    if (v === "inf") return "\u221e";
    if (v === "-inf") return MINUS + "\u221e";
    if (v === "nan" || v === null || v === undefined) return "undefined";
    var s = Number(v).toFixed(nd);
    if (/^-0\.0*$/.test(s)) s = s.slice(1);
    return s.replace("-", MINUS);
  }
  /* An angle as the book states angles: degrees in [0, 360), always nd decimals. (The data
   * keep a rocker's theta1 continuous, so it may be negative there.) */
  function deg(v, nd) {
    var x = ((Number(v) % 360) + 360) % 360;
    var s = x.toFixed(nd);
    return parseFloat(s) >= 360 ? (0).toFixed(nd) : s;
  }
  var ANGLE_DECIMALS = 4;
  function el(tag, attrs, parent, svg) {
    var e = svg ? document.createElementNS(NS, tag) : document.createElement(tag);
    for (var k in attrs) if (Object.prototype.hasOwnProperty.call(attrs, k)) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function lerp(a, b, f) { return a + (b - a) * f; }

  /* End points of the line l0 x + l1 y + l2 = 0 inside the box [x0, y0, x1, y1], or null. */
  function clipLine(l, box) {
    var pts = [], x, y, i;
    if (Math.abs(l[1]) > 1e-12) {
      for (i = 0; i < 2; i++) {
        x = i === 0 ? box[0] : box[2];
        y = -(l[0] * x + l[2]) / l[1];
        if (y >= box[1] - 1e-9 && y <= box[3] + 1e-9) pts.push([x, y]);
      }
    }
    if (Math.abs(l[0]) > 1e-12) {
      for (i = 0; i < 2; i++) {
        y = box[i === 0 ? 1 : 3];
        x = -(l[1] * y + l[2]) / l[0];
        if (x >= box[0] - 1e-9 && x <= box[2] + 1e-9) pts.push([x, y]);
      }
    }
    if (pts.length < 2) return null;
    pts.sort(function (p, q) { return p[0] - q[0] || p[1] - q[1]; });
    return [pts[0], pts[pts.length - 1]];
  }
  function lineThrough(p, q) {
    return [p[1] - q[1], q[0] - p[0], p[0] * q[1] - q[0] * p[1]];
  }

  function Explorer(root, data) {
    this.root = root;
    this.d = data;
    this.mode = root.getAttribute("data-mode") === "plus" ? "plus" : "minus";
    this.playing = false;
    this.dir = 1;
    this.t = null; /* theta1 while animating (fractional position) */
    this.build();
    var t0 = parseFloat(root.getAttribute("data-theta1"));
    this.setIndex(this.nearest(this.mode, isNaN(t0) ? this.m().theta[0][0] : t0, null));
    var reduce = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
    if (root.hasAttribute("data-autoplay") && !reduce) this.play(true);
  }

  Explorer.prototype.m = function (mode) { return this.d.modes[mode || this.mode]; };

  Explorer.prototype.build = function () {
    var d = this.d, self = this, root = this.root;
    root.textContent = "";
    root.classList.add("fbx");
    var uid = "fbx" + Math.random().toString(36).slice(2, 8);

    var bar = el("div", { "class": "fbx-controls" }, root);
    this.btn = el("button", { type: "button", "class": "fbx-play", "aria-pressed": "false" }, bar);
    this.btn.textContent = "Play";
    this.btn.addEventListener("click", function () { self.play(!self.playing); });

    var modes = el("div", { "class": "fbx-modes", role: "radiogroup", "aria-label": "Assembly mode" }, bar);
    this.radios = {};
    ["minus", "plus"].forEach(function (mode) {
      var lab = el("label", { "class": "fbx-mode" }, modes);
      var r = el("input", { type: "radio", name: uid + "-mode", value: mode }, lab);
      lab.appendChild(document.createTextNode(" mode " + mode));
      r.addEventListener("change", function () { if (r.checked) self.setMode(mode); });
      self.radios[mode] = r;
    });

    var sl = el("label", { "class": "fbx-slider-label" }, bar);
    sl.appendChild(document.createTextNode("\u03b8\u2081 "));
    this.slider = el("input", { type: "range", "class": "fbx-slider", min: "0", step: "1",
                                "aria-label": "input angle theta1" }, sl);
    this.slider.addEventListener("input", function () {
      self.play(false);
      self.setIndex(parseInt(self.slider.value, 10));
    });
    this.theta1Out = el("output", { "class": "fbx-theta1" }, bar);

    this.jumps = el("div", { "class": "fbx-jumps" }, bar);

    /* drawing */
    var v = d.view;
    this.box = v;
    var w = v[2] - v[0], h = v[3] - v[1];
    this.unit = Math.max(w, h);
    var svg = el("svg", { "class": "fbx-view", viewBox: [v[0], -v[3], w, h].join(" "),
                          role: "img", tabindex: "0", focusable: "true" }, root, true);
    this.svgTitle = el("title", {}, svg, true);
    this.svg = svg;
    var g = function (cls) { return el("g", { "class": cls }, svg, true); };
    this.gLines = g("fbx-lines");
    this.gAxis = g("fbx-axis-g");
    this.gLinks = g("fbx-links");
    this.gCentres = g("fbx-centres");
    this.lines = {};
    Object.keys(d.kennedy).forEach(function (key, i) {
      var ln = el("line", { "class": "fbx-kennedy fbx-k" + i, "data-ratio": key }, self.gLines, true);
      self.lines[key] = ln;
    });
    this.axis = el("line", { "class": "fbx-axis" }, this.gAxis, true);
    this.ground = el("line", { "class": "fbx-ground", x1: 0, y1: 0, x2: d.linkage[3], y2: 0 }, this.gLinks, true);
    this.link = {};
    [1, 2, 3].forEach(function (k) {
      self.link[k] = el("line", { "class": "fbx-link fbx-a" + k }, self.gLinks, true);
    });
    this.centre = {};
    var r = 0.011 * this.unit, fs = 0.03 * this.unit;
    ["P14", "P34", "P12", "P23", "P13", "P24"].forEach(function (name) {
      var sec = name === "P13" || name === "P24";
      var c = el("g", { "class": "fbx-centre" + (sec ? " fbx-secondary" : "") }, self.gCentres, true);
      var dot = el("circle", { r: sec ? r * 1.1 : r }, c, true);
      var txt = el("text", { "font-size": fs, dx: 1.2 * r, dy: -1.2 * r }, c, true);
      txt.textContent = "P" + sub(name.slice(1));
      self.centre[name] = { g: c, dot: dot, txt: txt, name: name };
    });
    this.place(this.centre.P14, [0, 0]);
    this.place(this.centre.P34, [d.linkage[3], 0]);

    svg.addEventListener("keydown", function (e) { self.key(e); });

    /* numbers */
    var table = el("table", { "class": "fbx-ratios" }, root);
    var cap = el("caption", {}, table);
    cap.textContent = "Signed velocity ratios";
    var tb = el("tbody", {}, table);
    this.cells = {};
    d.ratios.forEach(function (key) {
      var tr = el("tr", {}, tb);
      var th = el("th", { scope: "row" }, tr);
      th.textContent = ratioLabel(key);
      var td = el("td", { "class": "fbx-ratio", "data-ratio": key }, tr);
      self.cells[key] = td;
      var src = el("td", { "class": "fbx-source" }, tr);
      var line = d.kennedy[key];
      src.textContent = line ? "line " + line.map(function (n) { return "P" + sub(n.slice(1)); }).join("\u2013")
                             : "no Kennedy line";
      if (line) {
        tr.classList.add("fbx-has-line");
        var on = function () { self.lines[key].classList.add("fbx-hl"); };
        var off = function () { self.lines[key].classList.remove("fbx-hl"); };
        tr.addEventListener("mouseenter", on);
        tr.addEventListener("mouseleave", off);
        // the keyboard too: the row takes focus and highlights its line while focused
        tr.setAttribute("tabindex", "0");
        tr.addEventListener("focus", on);
        tr.addEventListener("blur", off);
      }
    });
    this.table = table;
    this.anglesOut = el("p", { "class": "fbx-angles" }, root);
    this.live = el("p", { "class": "fbx-sr", "aria-live": "polite" }, root);
  };

  Explorer.prototype.place = function (c, p, clamp) {
    if (!p) { c.g.setAttribute("visibility", "hidden"); return; }
    c.g.removeAttribute("visibility");
    var b = this.box, x = p[0], y = p[1], off = false;
    if (clamp) {
      var m = 0.02 * this.unit;
      var cx = Math.min(Math.max(x, b[0] + m), b[2] - 4 * m);
      var cy = Math.min(Math.max(y, b[1] + m), b[3] - m);
      off = cx !== x || cy !== y;
      x = cx; y = cy;
    }
    c.dot.setAttribute("cx", x); c.dot.setAttribute("cy", -y);
    c.txt.setAttribute("x", x); c.txt.setAttribute("y", -y);
    c.g.classList.toggle("fbx-offview", off);
    c.txt.textContent = "P" + sub(c.name.slice(1)) + (off ? " \u2192" : "");
  };

  Explorer.prototype.segment = function (mode, k) {
    var segs = this.m(mode).segments;
    for (var i = 0; i < segs.length; i++) if (k >= segs[i][0] && k <= segs[i][1]) return segs[i];
    return segs[0];
  };

  /* Index of the sample nearest theta1 (within segment seg if given). */
  Explorer.prototype.nearest = function (mode, t, seg) {
    var th = this.m(mode).theta, best = 0, bd = Infinity;
    var lo = seg ? seg[0] : 0, hi = seg ? seg[1] : th.length - 1;
    for (var k = lo; k <= hi; k++) {
      var dd = Math.abs(th[k][0] - t);
      if (dd < bd) { bd = dd; best = k; }
    }
    return best;
  };

  /* The state at sample k (exact package numbers). */
  Explorer.prototype.sample = function (k) {
    var m = this.m(), r = {};
    this.d.ratios.forEach(function (key) { r[key] = m.ratio[key][k]; });
    return { theta: m.theta[k], P12: m.P12[k], P23: m.P23[k], P13: m.P13[k], P24: m.P24[k],
             axis: m.axis[k], ratio: r };
  };

  /* The state between samples k and k + 1 at fraction f (drawing only). */
  Explorer.prototype.between = function (k, f) {
    var a = this.sample(k), b = this.sample(k + 1), near = f < 0.5 ? a : b, big = this.unit;
    function pt(p, q) {
      if (!p || !q) return f < 0.5 ? p : q;
      if (Math.abs(p[0] - q[0]) + Math.abs(p[1] - q[1]) > big) return f < 0.5 ? p : q;
      return [lerp(p[0], q[0], f), lerp(p[1], q[1], f)];
    }
    var out = { theta: a.theta.map(function (x, i) { return lerp(x, b.theta[i], f); }),
                P12: pt(a.P12, b.P12), P23: pt(a.P23, b.P23), P13: pt(a.P13, b.P13),
                P24: pt(a.P24, b.P24), ratio: {} };
    for (var i = 1; i < 4; i++) if (Math.abs(b.theta[i] - a.theta[i]) > 180) out.theta[i] = near.theta[i];
    if (a.axis && b.axis && a.axis[0] * b.axis[0] + a.axis[1] * b.axis[1] > 0.9) {
      out.axis = a.axis.map(function (x, i) { return lerp(x, b.axis[i], f); });
    } else {
      out.axis = near.axis;
    }
    this.d.ratios.forEach(function (key) {
      var x = a.ratio[key], y = b.ratio[key];
      out.ratio[key] = (typeof x === "number" && typeof y === "number" && Math.abs(y - x) < 1)
        ? lerp(x, y, f) : near.ratio[key];
    });
    return out;
  };

  Explorer.prototype.draw = function (s, exact) {
    var self = this, box = this.box;
    var P14 = [0, 0], P34 = [this.d.linkage[3], 0];
    function seg(node, p, q) {
      node.setAttribute("x1", p[0]); node.setAttribute("y1", -p[1]);
      node.setAttribute("x2", q[0]); node.setAttribute("y2", -q[1]);
    }
    function inf(node, l) {
      var c = l ? clipLine(l, box) : null;
      if (!c) { node.setAttribute("visibility", "hidden"); return; }
      node.removeAttribute("visibility");
      seg(node, c[0], c[1]);
    }
    seg(this.link[1], P14, s.P12);
    seg(this.link[2], s.P12, s.P23);
    seg(this.link[3], P34, s.P23);
    var joints = { P14: P14, P34: P34, P12: s.P12, P23: s.P23 };
    Object.keys(this.d.kennedy).forEach(function (key) {
      var names = self.d.kennedy[key].filter(function (n) { return joints[n]; });
      inf(self.lines[key], lineThrough(joints[names[0]], joints[names[1]]));
    });
    inf(this.axis, s.axis);
    this.place(this.centre.P12, s.P12);
    this.place(this.centre.P23, s.P23);
    this.place(this.centre.P13, s.P13, true);
    this.place(this.centre.P24, s.P24, true);
    var nd = exact ? 4 : 2;
    this.d.ratios.forEach(function (key) { self.cells[key].textContent = fmt(s.ratio[key], nd); });
    var t = s.theta;
    var nda = ANGLE_DECIMALS;
    this.theta1Out.textContent = "\u03b8\u2081 = " + deg(t[0], nda) + "\u00b0";
    this.anglesOut.textContent = "\u03b8\u2082 = " + deg(t[1], nda) + "\u00b0, \u03b8\u2083 = " +
      deg(t[2], nda) + "\u00b0, \u03b8\u2084 = " + deg(t[3], nda) + "\u00b0 (mode " + this.mode + ")";
    var inf13 = s.P13 ? "" : "; P13 at infinity";
    var inf24 = s.P24 ? "" : "; P24 at infinity";
    var txt = "theta1 " + deg(t[0], 2) + " degrees, mode " + this.mode + "; theta4'/theta1' " +
      fmt(s.ratio["4/1"], 4) + inf13 + inf24;
    this.svgTitle.textContent = "Linkage at " + txt;
    this.slider.setAttribute("aria-valuetext", deg(t[0], 2) + " degrees");
    if (exact) this.live.textContent = txt;
  };

  Explorer.prototype.setIndex = function (k) {
    var m = this.m(), n = m.theta.length;
    k = Math.max(0, Math.min(n - 1, k));
    this.k = k;
    this.t = m.theta[k][0];
    this.slider.max = String(n - 1);
    this.slider.value = String(k);
    this.radios[this.mode].checked = true;
    this.root.setAttribute("data-state-mode", this.mode);
    this.root.setAttribute("data-state-index", String(k));
    this.draw(this.sample(k), true);
    this.markJumps();
  };

  Explorer.prototype.markJumps = function () {
    var self = this, m = this.m();
    if (this.jumpsFor === this.mode) return;
    this.jumpsFor = this.mode;
    this.jumps.textContent = "";
    var names = { "ratio-min": "min ratio", "ratio-max": "max ratio", "unit-ratio": "ratio 1" };
    m.marks.forEach(function (mk) {
      var b = el("button", { type: "button", "class": "fbx-jump", "data-kind": mk.kind }, self.jumps);
      b.textContent = names[mk.kind] + " (" + deg(mk.theta1, 2) + "\u00b0)";
      b.title = "Go to theta1 = " + deg(mk.theta1, ANGLE_DECIMALS) + " degrees";
      b.addEventListener("click", function () { self.play(false); self.setIndex(mk.index); });
    });
  };

  Explorer.prototype.setMode = function (mode) {
    if (mode === this.mode) return;
    var t = this.t;
    this.mode = mode;
    this.setIndex(this.nearest(mode, t, null));
  };

  Explorer.prototype.key = function (e) {
    var step = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10 }[e.key];
    if (step) { this.play(false); this.setIndex(this.k + step); e.preventDefault(); return; }
    if (e.key === "Home") { this.play(false); this.setIndex(0); e.preventDefault(); return; }
    if (e.key === "End") { this.play(false); this.setIndex(this.m().theta.length - 1); e.preventDefault(); return; }
    if (e.key === " " || e.key === "Enter") { this.play(!this.playing); e.preventDefault(); return; }
    if (e.key === "m" || e.key === "M") { this.setMode(this.mode === "minus" ? "plus" : "minus"); }
  };

  Explorer.prototype.play = function (on) {
    var self = this;
    if (on === this.playing) return;
    this.playing = on;
    this.btn.textContent = on ? "Pause" : "Play";
    this.btn.setAttribute("aria-pressed", on ? "true" : "false");
    this.live.setAttribute("aria-live", on ? "off" : "polite");
    this.root.classList.toggle("fbx-playing", on);
    if (!on) {
      if (this.raf) cancelAnimationFrame(this.raf);
      this.raf = null;
      this.setIndex(this.nearest(this.mode, this.t, this.segment(this.mode, this.k)));
      return;
    }
    var last = null;
    function frame(ts) {
      if (!self.playing) return;
      if (last !== null) self.advance(Math.min(0.1, (ts - last) / 1000) * SPEED);
      last = ts;
      self.raf = requestAnimationFrame(frame);
    }
    this.raf = requestAnimationFrame(frame);
  };

  /* Move theta1 by dt degrees along the motion: a crank wraps round; a rocker reverses at the
   * end of its range and carries on in the other assembly mode (the two modes meet there). */
  Explorer.prototype.advance = function (dt) {
    var m = this.m(), s = this.segment(this.mode, this.k), th = m.theta;
    var lo = th[s[0]][0], hi = th[s[1]][0], t = this.t + this.dir * dt;
    if (t > hi || t < lo) {
      if (this.d.full_turn) {
        t = t > hi ? lo + (t - hi) : hi - (lo - t);
      } else {
        t = t > hi ? hi - (t - hi) : lo + (lo - t);
        this.dir = -this.dir;
        this.mode = this.mode === "minus" ? "plus" : "minus";
        this.jumpsFor = null;
        this.markJumps();
        this.radios[this.mode].checked = true;
        m = this.m(); th = m.theta;
        s = this.segment(this.mode, this.nearest(this.mode, t, null));
      }
    }
    this.t = t;
    var k = s[0];
    while (k < s[1] - 1 && th[k + 1][0] <= t) k++;
    var f = Math.max(0, Math.min(1, (t - th[k][0]) / (th[k + 1][0] - th[k][0] || 1)));
    this.k = f < 0.5 ? k : k + 1;
    this.slider.value = String(this.k);
    this.root.setAttribute("data-state-index", String(this.k));
    this.draw(this.between(k, f), false);
  };

  function load(root) {
    var inline = root.querySelector('script[type="application/json"]');
    if (inline) return Promise.resolve(JSON.parse(inline.textContent));
    var src = root.getAttribute("data-src");
    if (!src) return Promise.reject(new Error("fourbar-explorer: no data-src"));
    return fetch(src).then(function (r) {
      if (!r.ok) throw new Error("fourbar-explorer: " + src + ": HTTP " + r.status);
      return r.json();
    });
  }

  function initAll() {
    var roots = document.querySelectorAll(".fourbar-explorer");
    Array.prototype.forEach.call(roots, function (root) {
      if (root.getAttribute("data-fbx-ready")) return;
      root.setAttribute("data-fbx-ready", "loading");
      load(root).then(function (d) {
        if (d.format !== "fourbar-explorer/1") throw new Error("fourbar-explorer: unknown format " + d.format);
        root.fbx = new Explorer(root, d);
        root.setAttribute("data-fbx-ready", "yes");
      }).catch(function (err) {
        root.setAttribute("data-fbx-ready", "error");
        root.textContent = "The linkage explorer could not load its data (" + err.message + ").";
        if (window.console) console.error(err);
      });
    });
  }

  window.fourbarExplorer = { init: initAll, Explorer: Explorer };
  if (window.document$ && typeof window.document$.subscribe === "function") {
    window.document$.subscribe(initAll);
  } else if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", initAll);
  } else {
    initAll();
  }
})();

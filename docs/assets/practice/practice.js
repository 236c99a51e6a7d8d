/* practice.js: the lectures' practice sets (hand-written; the sets' parameters are generated
   into practice-sets.js from fourbar/content/practice.py, the one source).

   A variant number seeds mulberry32 exactly as fourbar.content.practice.Rng does; the draw,
   its rejection tests and the answers follow fourbar.content.practice.draw step for step,
   with the numbers of window.FourbarKernel (the explorer's kernel, generated from the
   package). The page never holds an answer key: it computes the variant it shows. */
(function () {
  "use strict";
  var S = window.FourbarPracticeSets;
  var RAD = Math.PI / 180;

  // -- the generator (fourbar.content.practice: Rng, seed_of, grashof_tenths, draw) ----------
  function Rng(seed) { this.a = seed >>> 0; }
  Rng.prototype.next = function () {
    this.a = (this.a + 0x6D2B79F5) >>> 0;
    var a = this.a;
    var t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = ((t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t) >>> 0;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  Rng.prototype.below = function (n) { return Math.floor(this.next() * n); };
  Rng.prototype.between = function (lo, hi) { return lo + this.below(hi - lo + 1); };

  function seedOf(set, variant) {
    return (Math.imul(variant, 0x9E3779B1 | 0) + set.salt) >>> 0;
  }

  function grashofTenths(t) {
    var s = Math.min.apply(null, t), l = Math.max.apply(null, t);
    var total = t[0] + t[1] + t[2] + t[3];
    var count = t.filter(function (x) { return x === s; }).length;
    if (count !== 1 || l > S.MAX_LONGEST_OVER_SHORTEST * s || l + S.CLOSE_MARGIN > total - l) {
      return null;
    }
    var excess = 2 * (s + l) - total;
    if (Math.abs(excess) < 2 * S.CHANGE_POINT_MARGIN) return null;
    if (excess > 0) return "triple-rocker";
    return ["crank-rocker", "double-rocker", "rocker-crank", "drag-link"][t.indexOf(s)];
  }

  function drawGivens(set, rng) {
    var t = [0, 1, 2, 3].map(function () { return rng.between(S.LENGTH_MIN, S.LENGTH_MAX); });
    var p = {links: t.map(function (x) { return x / 10; }), theta1: rng.below(360),
             mode: ["minus", "plus"][rng.below(2)]};
    if (set.given.indexOf("omega1") >= 0) p.omega1 = rng.between(S.OMEGA1[0], S.OMEGA1[1]);
    if (set.given.indexOf("alpha1") >= 0) p.alpha1 = rng.between(S.ALPHA1[0], S.ALPHA1[1]);
    if (set.given.indexOf("coupler") >= 0) {
      p.coupler = [rng.between(S.COUPLER_U[0], S.COUPLER_U[1]) / 10,
                   rng.between(S.COUPLER_V[0], S.COUPLER_V[1]) / 10];
    }
    if (t.every(function (x) { return x % 5 === 0; })) return null;
    var kind = grashofTenths(t);
    if (kind === null || set.kinds.indexOf(kind) < 0) return null;
    p.kind = kind;
    return p;
  }

  function other(mode) { return mode === "minus" ? "plus" : "minus"; }
  function wrap(x) { return ((x % 360) + 360) % 360; }

  function analyze(p, mode, theta1) {
    return window.FourbarKernel.analyze({a: p.links, theta1: theta1 === undefined ? p.theta1 : theta1,
      mode: mode || p.mode, omega1: p.omega1 === undefined ? 1 : p.omega1,
      alpha1: p.alpha1 === undefined ? 0 : p.alpha1});
  }

  function poseOk(r) {
    var t1 = r.theta["1"] * RAD, t2 = r.theta["2"] * RAD, t3 = r.theta["3"] * RAD,
        t4 = r.theta["4"] * RAD;
    if (r.flags.length || Math.abs(Math.sin(t3)) < S.MIN_SIN_TRANSMISSION ||
        Math.abs(Math.sin(t2)) < S.MIN_SIN_LINE || Math.abs(Math.sin(t4 - t1)) < S.MIN_SIN_LINE) {
      return false;
    }
    return [2, 3, 4].every(function (i) {
      var x = r.ratios[i + "/1"];
      return x !== null && Math.abs(x) <= S.MAX_RATIO;
    });
  }

  // -- extras the kernel does not return, computed from what it does -------------------------
  function transmission(r) {  // the interior angle at P23 (fourbar: transmission, 0..180)
    var b = r.icv.P12, c = r.icv.P23, d = r.icv.P34;
    var ux = b[0] - c[0], uy = b[1] - c[1], vx = d[0] - c[0], vy = d[1] - c[1];
    return Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy) / RAD;
  }

  function couplerPoint(r, uv) {  // C = P12 + U e + V e_perp, its velocity from the rates
    var b = r.icv.P12, c = r.icv.P23;
    var ex = c[0] - b[0], ey = c[1] - b[1], n = Math.hypot(ex, ey);
    ex /= n; ey /= n;
    var ox = uv[0] * ex - uv[1] * ey, oy = uv[0] * ey + uv[1] * ex;
    var w1 = r.omega["1"], phi2dot = r.omega["1"] + r.omega["2"];
    return {xy: [b[0] + ox, b[1] + oy], off: [ox, oy], p12: b,
            v: [-w1 * b[1] - phi2dot * oy, w1 * b[0] + phi2dot * ox]};
  }

  function jerk4(p, r, mode) {  // θ⃛4 = θ̇1 dθ̈4/dθ1 at constant θ̇1 (five-point difference)
    if (r.jerk) return r.jerk["4"];
    var h = 1e-3;  // radians
    var at = function (k) { return analyze(p, mode, p.theta1 + k * h / RAD).alpha["4"]; };
    return r.omega["1"] * (at(-2) - 8 * at(-1) + 8 * at(1) - at(2)) / (12 * h);
  }

  function modeExtremes(ext, mode) {
    var e = ext.modes.filter(function (m) { return m.mode === mode; })[0];
    var hi = e.ratio_extrema.filter(function (x) { return x.kind === "max"; });
    var lo = e.ratio_extrema.filter(function (x) { return x.kind === "min"; });
    return hi.length === 1 && lo.length === 1 ? [hi[0], lo[0]] : null;
  }

  function inv(x) { return x ? 1 / x : null; }
  function neg(x) { return x ? -x : null; }

  // -- the answers: fourbar.content.practice._solve_* with the kernel's numbers --------------
  var SOLVERS = {
    "positions": function (c) {
      var th = c.r.theta, swing = NaN, rom = window.FourbarKernel.range(c.p.links) || [];
      rom.forEach(function (iv) {
        [-1, 0, 1].forEach(function (k) {
          var t = c.p.theta1 + 360 * k;
          if (iv[0] <= t && t <= iv[1]) { swing = iv[1] - iv[0]; c.interval = iv; }
        });
      });
      return [{grashof: c.r.grashof, theta4: th["4"], theta2: th["2"], swing: swing}, {
        theta4: {mode: c.ro.theta["4"], radians: th["4"] * RAD, sign: wrap(-th["4"])},
        theta2: {absolute: wrap(c.p.theta1 + th["2"]), mode: c.ro.theta["2"],
                 radians: th["2"] * RAD},
        swing: {radians: swing * RAD}}];
    },
    "io-equations": function (c) {
      var th = c.r.theta, v4 = c.r.v["4"], v2 = c.r.v["2"];
      return [{v4: v4, v2: v2}, {
        v4: {mode: c.ro.v["4"], "tan-radians": Math.tan(th["4"] / 2),
             "full-angle": Math.tan(th["4"] * RAD), sign: neg(v4)},
        v2: {absolute: Math.tan((c.p.theta1 + th["2"]) * RAD / 2), mode: c.ro.v["2"],
             "tan-radians": Math.tan(th["2"] / 2)}}];
    },
    "velocity-ratios": function (c) {
      var r41 = c.r.ratios["4/1"], r32 = c.r.ratios["3/2"], w2 = c.r.omega["2"];
      return [{r41: r41, r32: r32, omega2: w2}, {
        r41: {inverted: inv(r41), sign: -r41, mode: c.ro.ratios["4/1"]},
        r32: {inverted: inv(r32), sign: -r32, mode: c.ro.ratios["3/2"]},
        omega2: {absolute: c.r.omega["1"] + w2, degrees: w2 / RAD, mode: c.ro.omega["2"],
                 sign: -w2}}];
    },
    "instant-centres": function (c) {
      var p13 = c.r.icv.P13, p24 = c.r.icv.P24, q13 = c.ro.icv.P13, q24 = c.ro.icv.P24;
      var x13 = p13 ? p13[0] : null, y24 = p24 ? p24[1] : null, r41 = c.r.ratios["4/1"];
      return [{p13x: x13 === null ? NaN : x13, p24y: y24 === null ? NaN : y24, r41: r41}, {
        p13x: {mode: q13 ? q13[0] : null, sign: neg(x13)},
        p24y: {mode: q24 ? q24[1] : null, sign: neg(y24)},
        r41: {inverted: inv(r41), sign: -r41, mode: c.ro.ratios["4/1"]}}];
    },
    "extreme-ratios": function (c) {
      var ext = window.FourbarKernel.extrema(c.p.links, 1);
      var mine = modeExtremes(ext, c.p.mode), theirs = modeExtremes(ext, other(c.p.mode));
      if (!mine || !theirs) return [{rmax: NaN, thmax: NaN, rmin: NaN}, {}];
      var hi = mine[0], lo = mine[1];
      c.ext = {hi: hi, lo: lo};
      return [{rmax: hi.ratio, thmax: hi.theta1, rmin: lo.ratio}, {
        rmax: {inverted: inv(hi.ratio), "other-extreme": lo.ratio, sign: -hi.ratio},
        thmax: {mode: theirs[0].theta1, radians: hi.theta1 * RAD, "other-extreme": lo.theta1},
        rmin: {inverted: inv(lo.ratio), "other-extreme": hi.ratio, sign: -lo.ratio}}];
    },
    "acceleration": function (c) {
      var a4 = c.r.alpha["4"], a2 = c.r.alpha["2"];
      return [{alpha4: a4, alpha2: a2}, {
        alpha4: {mode: c.ro.alpha["4"], sign: -a4, degrees: a4 / RAD},
        alpha2: {absolute: c.r.alpha["1"] + a2, mode: c.ro.alpha["2"], sign: -a2}}];
    },
    "transmission": function (c) {
      var mu = transmission(c.r);
      var ends = [0, 180].map(function (t) { return transmission(analyze(c.p, c.p.mode, t)); });
      var mumin = Math.min(ends[0], ends[1]), mumax = Math.max(ends[0], ends[1]);
      c.ends = ends;
      return [{mu: mu, mumin: mumin}, {
        mu: {"joint-angle": wrap(c.r.theta["3"]), supplement: 180 - mu, radians: mu * RAD},
        mumin: {"other-extreme": mumax, supplement: 180 - mumin, radians: mumin * RAD}}];
    },
    "coupler-point": function (c) {
      var uv = c.p.coupler, k = couplerPoint(c.r, uv), ko = couplerPoint(c.ro, uv);
      var t2 = c.r.theta["2"] * RAD, b = k.p12;
      var rx = uv[0] * Math.cos(t2) - uv[1] * Math.sin(t2);
      var ry = uv[0] * Math.sin(t2) + uv[1] * Math.cos(t2);
      var w1 = c.r.omega["1"], w2 = c.r.omega["2"];
      var rv = [-w1 * b[1] - w2 * k.off[1], w1 * b[0] + w2 * k.off[0]];
      var speed = Math.hypot(k.v[0], k.v[1]);
      c.coupler = k;
      return [{cx: k.xy[0], cy: k.xy[1], speed: speed}, {
        cx: {mode: ko.xy[0], relative: b[0] + rx},
        cy: {mode: ko.xy[1], relative: b[1] + ry},
        speed: {mode: Math.hypot(ko.v[0], ko.v[1]), relative: Math.hypot(rv[0], rv[1]),
                degrees: speed / RAD}}];
    },
    "jerk": function (c) {
      var a4 = c.r.alpha["4"], j4 = jerk4(c.p, c.r, c.p.mode), jo = jerk4(c.p, c.ro, other(c.p.mode));
      return [{alpha4: a4, jerk4: j4}, {
        alpha4: {mode: c.ro.alpha["4"], sign: -a4, degrees: a4 / RAD},
        jerk4: {mode: jo, sign: -j4, degrees: j4 / RAD}}];
    }
  };

  function tolerance(q, v) { return Math.max(q.tol_abs, q.tol_rel * Math.abs(v)); }
  function distance(q, x, y) {
    var d = Math.abs(x - y);
    return q.kind === "angle" ? Math.min(d % 360, 360 - d % 360) : d;
  }

  function keepTraps(q, value, raw) {  // fourbar.content.practice.keep_traps
    var kept = {}, sep = S.TRAP_SEPARATION * tolerance(q, value);
    if (q.kind === "choice" || !raw) return kept;
    q.traps.forEach(function (kind) {
      var t = raw[kind];
      if (t === null || t === undefined || !isFinite(t)) return;
      if (distance(q, t, value) <= sep) return;
      for (var k in kept) { if (distance(q, t, kept[k]) <= sep) return; }
      kept[kind] = t;
    });
    return kept;
  }

  function solved(set, p) {
    var c = {p: p, r: analyze(p), ro: analyze(p, other(p.mode))};
    var out = SOLVERS[set.name](c);
    c.values = out[0];
    c.traps = {};
    var ok = true;
    set.questions.forEach(function (q) {
      var v = c.values[q.name];
      c.traps[q.name] = keepTraps(q, v, out[1][q.name]);
      if (q.kind !== "choice" && (v === null || !isFinite(v) ||
          (q.kind !== "angle" && Math.abs(v) > S.MAX_SIZE))) ok = false;
    });
    return ok ? c : null;
  }

  function draw(set, variant) {  // fourbar.content.practice.draw
    var rng = new Rng(seedOf(set, variant));
    for (var i = 0; i < S.MAX_DRAWS; i++) {
      var p = drawGivens(set, rng);
      if (!p) continue;
      try {
        if (!poseOk(analyze(p))) continue;
        var c = solved(set, p);
        if (c) return c;
      } catch (e) {
        if (!e || !e.kind) throw e;  // the kernel's own errors: redraw
      }
    }
    return null;
  }

  // -- formatting and the worked solutions ---------------------------------------------------
  function f(x, nd) {  // a number to 4 places (a centre at infinity prints as ∞)
    if (x === null || x === undefined || !isFinite(x)) return "∞";
    return (Math.abs(x) < 5e-13 ? 0 : x).toFixed(nd === undefined ? 4 : nd);
  }
  function len(x) { return String(Math.round(x * 10) / 10); }
  var SUB = {"1": "₁", "2": "₂", "3": "₃", "4": "₄"};

  function givenText(set, p) {
    var a = p.links;
    var parts = ["a₁ = " + len(a[0]) + ", a₂ = " + len(a[1]) + ", a₃ = " + len(a[2]) +
                 ", a₄ = " + len(a[3])];
    if (set.given.indexOf("theta1") >= 0) parts.push("θ₁ = " + p.theta1 + "°");
    parts.push('assembly mode "' + p.mode + '"');
    if (p.omega1 !== undefined) parts.push("θ̇₁ = " + p.omega1 + " rad/s");
    if (p.alpha1 !== undefined) parts.push("θ̈₁ = " + p.alpha1 + " rad/s²");
    if (p.coupler) parts.push("C at (U, V) = (" + len(p.coupler[0]) + ", " + len(p.coupler[1]) + ")");
    return parts.join("; ") + ".";
  }

  function poseSteps(c) {
    var th = c.r.theta, b = c.r.icv.P12, q = c.r.icv.P23;
    return [
      "Close the loop (Lecture 1): P12 = a₁(cos θ₁, sin θ₁) = (" + f(b[0]) + ", " + f(b[1]) +
      "); P23 is where the circles of radius a₂ about P12 and a₃ about P34 = (a₄, 0) meet, on " +
      'the side of mode "' + c.p.mode + '": P23 = (' + f(q[0]) + ", " + f(q[1]) + ").",
      "The joint angles: θ₂ = " + f(th["2"]) + "° (coupler relative to a₁), θ₃ = " + f(th["3"]) +
      "°, θ₄ = " + f(th["4"]) + "° (check: θ₁ + θ₂ + θ₃ = θ₄ + 180° modulo 360°)."
    ];
  }

  function basisSteps(c) {
    var th = c.r.theta, a = c.p.links;
    var m1 = a[1] * a[2] * Math.sin(th["3"] * RAD), m4 = a[0] * a[1] * Math.sin(th["2"] * RAD);
    var n2 = a[0] * a[2] * Math.sin((th["4"] - th["1"]) * RAD);
    return ["The velocity basis (Lecture 3, Eq. 21): m₁ = a₂a₃ sin θ₃ = " + f(m1) +
            ", n₂ = a₁a₃ sin(θ₄ − θ₁) = " + f(n2) + ", m₄ = a₁a₂ sin θ₂ = " + f(m4) +
            "; the rates (θ̇₁, θ̇₂, θ̇₃, θ̇₄) are proportional to (m₁, n₂ − m₁, m₄ − n₂, m₄)."];
  }

  var STEPS = {
    "positions": function (c) {
      var a = c.p.links.slice().sort(function (x, y) { return x - y; });
      var iv = c.interval;
      return ["Grashof (Lecture 1): s + l = " + len(a[0] + a[3]) + " against p + q = " +
              len(a[1] + a[2]) + "; the shortest link and the sum give the class " +
              c.values.grashof + "."].concat(poseSteps(c), [
              "The input a₁ does not turn fully: its range holding θ₁ runs from " + f(iv[0]) +
              "° to " + f(iv[1]) + "° (the limits are where a₂ and a₃ are in line), a swing of " +
              f(c.values.swing) + "°."]);
    },
    "io-equations": function (c) {
      return poseSteps(c).concat(["Half-angle parameters (Lecture 2): v₄ = tan(θ₄/2) = tan(" +
        f(c.r.theta["4"] / 2) + "°) = " + f(c.values.v4) + ", v₂ = tan(θ₂/2) = tan(" +
        f(c.r.theta["2"] / 2) + "°) = " + f(c.values.v2) + "."]);
    },
    "velocity-ratios": function (c) {
      return poseSteps(c).concat(basisSteps(c), [
        "So θ̇₄/θ̇₁ = " + f(c.values.r41) + " and θ̇₃/θ̇₂ = " + f(c.values.r32) +
        "; θ̇₂ = (θ̇₂/θ̇₁) θ̇₁ = " + f(c.r.ratios["2/1"]) + " × " + c.p.omega1 + " = " +
        f(c.values.omega2) + " rad/s."]);
    },
    "instant-centres": function (c) {
      var p13 = c.r.icv.P13, p24 = c.r.icv.P24;
      return poseSteps(c).concat([
        "P13 is where the coupler line P12P23 meets the ground line P14P34 (Aronhold-Kennedy): " +
        "P13 = (" + f(p13[0]) + ", " + f(p13[1]) + ").",
        "P24 is where the input line P14P12 meets the output line P34P23: P24 = (" + f(p24[0]) +
        ", " + f(p24[1]) + ").",
        "θ̇₄/θ̇₁ = P13/(P13 − a₄) = " + f(p13[0]) + "/(" + f(p13[0]) + " − " + len(c.p.links[3]) +
        ") = " + f(c.values.r41) + " (Lecture 4)."]);
    },
    "extreme-ratios": function (c) {
      return ["The input turns fully (" + c.p.kind + "). The ratio θ̇₄/θ̇₁ = P13/(P13 − a₄) " +
        "is extreme where the collineation axis is perpendicular to the coupler (Lecture 5, " +
        "Freudenstein's theorem); the kernel finds those poses along the " + c.p.mode +
        " branch as the zeros of θ̈₄ at constant θ̇₁.",
        "The largest ratio " + f(c.ext.hi.ratio) + " is at θ₁ = " + f(c.ext.hi.theta1) +
        "° (P13 = " + f(c.ext.hi.P13) + "), the smallest " + f(c.ext.lo.ratio) + " at θ₁ = " +
        f(c.ext.lo.theta1) + "° (P13 = " + f(c.ext.lo.P13) + ").",
        "In the other mode the extremes are the mirror images: the same ratios at −θ₁."];
    },
    "acceleration": function (c) {
      var al = c.r.alpha, om = c.r.omega;
      return poseSteps(c).concat(basisSteps(c), [
        "Rates for θ̇₁ = " + c.p.omega1 + " rad/s: θ̇₂ = " + f(om["2"]) + ", θ̇₃ = " +
        f(om["3"]) + ", θ̇₄ = " + f(om["4"]) + " rad/s.",
        "Differentiate the loop closure once more and solve the same linear system with the " +
        "new right-hand side (Lecture 6): θ̈₂ = " + f(al["2"]) + ", θ̈₃ = " + f(al["3"]) +
        ", θ̈₄ = " + f(al["4"]) + " rad/s² (θ̈₁ = " + c.p.alpha1 + " rad/s²)."]);
    },
    "transmission": function (c) {
      var a = c.p.links;
      return poseSteps(c).concat([
        "μ is the interior angle at P23 of the triangle P12 P23 P34: μ = " + f(c.values.mu) +
        "° (from θ₃ = " + f(c.r.theta["3"]) + "°: the angle between the links, folded into " +
        "0° to 180°).",
        "Over a full turn the diagonal P12P34 is shortest at θ₁ = 0° (" + len(Math.abs(a[3] - a[0])) +
        ") and longest at θ₁ = 180° (" + len(a[3] + a[0]) + "); by the law of cosines " +
        "cos μ = (a₂² + a₃² − d²)/(2a₂a₃), μ = " + f(c.ends[0]) + "° and " + f(c.ends[1]) +
        "°, so the smallest is " + f(c.values.mumin) + "° (Lecture 7)."]);
    },
    "coupler-point": function (c) {
      var k = c.coupler, om = c.r.omega;
      return poseSteps(c).concat([
        "The coupler's direction is φ₂ = θ₁ + θ₂ = " + f(wrap(c.p.theta1 + c.r.theta["2"])) +
        "°; C = P12 + U(cos φ₂, sin φ₂) + V(−sin φ₂, cos φ₂) = (" + f(k.xy[0]) + ", " +
        f(k.xy[1]) + ").",
        "Velocities (Lecture 8): v(P12) = θ̇₁ × P12, v(C) = v(P12) + φ̇₂ × (C − P12) with " +
        "φ̇₂ = θ̇₁ + θ̇₂ = " + f(om["1"] + om["2"]) + " rad/s: v(C) = (" + f(k.v[0]) + ", " +
        f(k.v[1]) + "), speed " + f(c.values.speed) + "."]);
    },
    "jerk": function (c) {
      return poseSteps(c).concat(basisSteps(c), [
        "At constant θ̇₁ = " + c.p.omega1 + " rad/s: θ̇₄ = " + f(c.r.omega["4"]) + " rad/s, θ̈₄ = " +
        f(c.values.alpha4) + " rad/s².",
        "Differentiating the loop closure a third time (Lecture 9) gives θ⃛₄ = " +
        f(c.values.jerk4) + " rad/s³ (the same as θ̇₁ dθ̈₄/dθ₁)."]);
    }
  };

  // -- the page ------------------------------------------------------------------------------
  function parseNumber(text) {
    var s = String(text).trim().replace(/\u2212/g, "-");
    if (s.indexOf(",") >= 0 && s.indexOf(".") < 0) s = s.replace(",", ".");
    if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(s)) return null;
    return parseFloat(s);
  }

  function hintFor(kind, c) {
    var h = S.HINTS[kind] || S.HINTS.wrong;
    return h.replace("{mode}", '"' + c.p.mode + '"')
      .replace("{turn}", c.p.mode === "minus" ? "clockwise" : "counter-clockwise")
      .replace("{sign}", c.p.mode === "minus" ? "negative" : "positive");
  }

  function judge(q, c, text) {
    var want = c.values[q.name];
    if (q.kind === "choice") {
      if (!text) return {state: "empty", text: "Pick a class."};
      return text === want ? {state: "right", text: "Right: " + want + "."}
                           : {state: "wrong", mistake: "choice", text: hintFor("choice", c)};
    }
    var x = parseNumber(text);
    if (x === null) return {state: "empty", text: "Type a number (for example 12.34 or -0.5)."};
    if (distance(q, x, want) <= tolerance(q, want)) {
      return {state: "right", text: "Right: " + f(want) + (q.unit === "°" ? "°" : "") + "."};
    }
    var traps = c.traps[q.name];
    for (var k in traps) {
      if (distance(q, x, traps[k]) <= tolerance(q, traps[k])) {
        return {state: "wrong", mistake: k, text: "Not accepted. " + hintFor(k, c)};
      }
    }
    return {state: "wrong", mistake: "wrong", text: hintFor("wrong", c)};
  }

  function Practice(root) {
    this.root = root;
    this.set = S.SETS[root.getAttribute("data-set")];
    this.set.name = root.getAttribute("data-set");
    this.field = root.querySelector(".fbp-variant");
    this.given = root.querySelector(".fbp-given");
    this.status = root.querySelector(".fbp-status");
    this.solution = root.querySelector(".fbp-solution");
    this.toggle = root.querySelector(".fbp-show");
    var self = this;
    root.querySelector(".fbp-new").addEventListener("click", function () {
      var n = 1 + Math.floor(Math.random() * S.MAX_VARIANT);
      self.field.value = String(n);
      self.load(n);
    });
    root.querySelector(".fbp-load-form").addEventListener("submit", function (ev) {
      ev.preventDefault();
      var n = parseNumber(self.field.value);
      if (n === null || n !== Math.floor(n) || n < 1 || n > S.MAX_VARIANT) {
        self.status.textContent = "A variant is a whole number from 1 to " + S.MAX_VARIANT + ".";
        return;
      }
      self.load(n);
    });
    root.querySelector(".fbp-form").addEventListener("submit", function (ev) {
      ev.preventDefault();
      self.check();
    });
    this.toggle.addEventListener("click", function () {
      self.ensure();
      var open = self.toggle.getAttribute("aria-expanded") === "true";
      self.toggle.setAttribute("aria-expanded", open ? "false" : "true");
      self.solution.hidden = open;
    });
    root.hidden = false;
    // The first variant is drawn when the reader comes within a screen of the set (or
    // focuses it): drawing solves the linkage (Lecture 5's set over its whole motion), and
    // nine sets at load held a phone's main thread (Lighthouse's total blocking time).
    var io = "IntersectionObserver" in window ? new IntersectionObserver(function (entries) {
      if (entries.some(function (e) { return e.isIntersecting; })) {
        io.disconnect();
        self.ensure();
      }
    }, {rootMargin: "100% 0px"}) : null;
    root.addEventListener("focusin", function () { self.ensure(); });
    if (io) io.observe(root); else this.ensure();
  }

  Practice.prototype.ensure = function () {
    if (!this.root.hasAttribute("data-variant")) this.load(parseNumber(this.field.value) || 1);
  };

  Practice.prototype.load = function (n) {
    var c = draw(this.set, n);
    this.c = c;
    this.root.setAttribute("data-variant", String(n));
    this.root.querySelectorAll(".fbp-answer").forEach(function (el) { el.value = ""; });
    this.root.querySelectorAll(".fbp-feedback").forEach(function (el) {
      el.textContent = ""; el.removeAttribute("data-state"); el.removeAttribute("data-mistake");
    });
    this.toggle.setAttribute("aria-expanded", "false");
    this.solution.hidden = true;
    if (!c) {
      this.given.textContent = "Variant " + n + " could not be drawn; try another number.";
      return;
    }
    this.given.textContent = "Variant " + n + ": " + givenText(this.set, c.p);
    this.given.setAttribute("data-params", JSON.stringify(c.p));
    this.status.textContent = "Variant " + n + " is shown.";
    var ol = document.createElement("ol");
    STEPS[this.set.name](c).forEach(function (s) {
      var li = document.createElement("li");
      li.textContent = s;
      ol.appendChild(li);
    });
    var set = this.set, answers = document.createElement("p");
    answers.textContent = "Answers: " + set.questions.map(function (q) {
      var v = c.values[q.name];
      return q.label.split(" (")[0] + " = " + (q.kind === "choice" ? v : f(v) +
        (q.unit === "°" ? "°" : q.unit ? " " + q.unit : ""));
    }).join("; ") + ".";
    this.solution.replaceChildren(ol, answers);
  };

  Practice.prototype.check = function () {
    if (!this.c) return;
    var c = this.c, root = this.root, right = 0;
    this.set.questions.forEach(function (q) {
      var input = root.querySelector('[data-q="' + q.name + '"]');
      var out = root.querySelector('[data-feedback="' + q.name + '"]');
      var v = judge(q, c, input.value);
      out.textContent = v.text;
      out.setAttribute("data-state", v.state);
      if (v.mistake) out.setAttribute("data-mistake", v.mistake);
      else out.removeAttribute("data-mistake");
      input.setAttribute("aria-invalid", v.state === "wrong" ? "true" : "false");
      if (v.state === "right") right++;
    });
    this.status.textContent = right + " of " + this.set.questions.length + " accepted.";
  };

  function start() {
    if (!S || !window.FourbarKernel) return;
    document.querySelectorAll(".fbp[data-set]").forEach(function (root) {
      if (!root.fbpStarted) { root.fbpStarted = true; new Practice(root); }
    });
  }

  window.FourbarPractice = {draw: function (name, n) {
    var set = S.SETS[name]; set.name = name; return draw(set, n);
  }, start: start};
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();

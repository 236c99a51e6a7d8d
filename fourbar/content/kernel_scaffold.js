  // ---- hand-written scaffold (fourbar/content/kernel_scaffold.js): position solving, flags,
  // the JSON shape and root finding; every formula above it is generated from sympy. ----
  var TWO_PI = 2.0 * Math.PI;
  var DEG = 180.0 / Math.PI;
  var RAD = Math.PI / 180.0;

  function fail(kind, message, extra) {
    var e = new Error(message);
    e.kind = kind;
    if (extra) { for (var k in extra) { e[k] = extra[k]; } }
    return e;
  }

  function copysign(x, s) {
    var m = Math.abs(x);
    return (s < 0 || Object.is(s, -0)) ? -m : m;
  }

  function finite(x) { return typeof x === "number" && isFinite(x); }

  // Linkage's checks (fourbar.linkage.Linkage.__post_init__)
  function lengths(a) {
    if (!Array.isArray(a) || a.length !== 4) {
      throw fail("input", "a must be four link lengths [a1, a2, a3, a4]");
    }
    var v = a.map(Number);
    for (var i = 0; i < 4; i++) {
      if (!finite(v[i]) || v[i] <= 0) {
        throw fail("input", "a" + (i + 1) + " must be a finite positive number, got " + a[i]);
      }
    }
    var total = v[0] + v[1] + v[2] + v[3];
    if (!finite(total)) { throw fail("input", "link lengths too large: their sum overflows"); }
    if (Math.min.apply(null, v) < K.MIN_RELATIVE_LENGTH * total) {
      throw fail("input", "a link shorter than " + K.MIN_RELATIVE_LENGTH +
                 " of the linkage's size cannot be computed in double precision");
    }
    var longest = Math.max.apply(null, v);
    var rest = total - longest;
    if (longest >= rest * (1.0 - K.REL_TOL)) {
      throw fail("input", "no closed chain: the longest link (" + longest +
                 ") must be shorter than the other three together (" + rest + ")");
    }
    return v;
  }

  // fourbar.linkage.grashof_class
  function grashof(a) {
    var v = lengths(a);
    var s = Math.min.apply(null, v), l = Math.max.apply(null, v);
    var sum = v[0] + v[1] + v[2] + v[3];
    var excess = (s + l) - (sum - s - l);
    if (Math.abs(excess) <= K.REL_TOL * sum) { return "change-point"; }
    if (excess > 0) { return "triple-rocker"; }
    return ["crank-rocker", "double-rocker", "rocker-crank", "drag-link"][v.indexOf(s)];
  }

  // fourbar.linkage.interior_angle, from the generated half-angle parts
  function interiorAngle(d, p, q) {
    var uv = halfAngleParts(d, p, q);
    if (uv[0] <= 0.0) { return 0.0; }
    if (uv[1] <= 0.0) { return Math.PI; }
    return 2.0 * Math.atan2(Math.sqrt(uv[0]), Math.sqrt(uv[1]));
  }

  // Linkage.range_of_motion(1): null when theta1 turns fully, else [[lo, hi], ...] degrees
  function range(a) {
    var v = lengths(a);
    var p = v[0], q = v[3], r = v[1], s = v[2], sgn = -1.0;
    var cLo = ((r - s) * (r - s) - p * p - q * q) / (2 * sgn * p * q);
    var cHi = ((r + s) * (r + s) - p * p - q * q) / (2 * sgn * p * q);
    var lo = Math.min(cLo, cHi), hi = Math.max(cLo, cHi);
    var tol = K.REL_TOL * 10;
    if (lo <= -1.0 - tol && hi >= 1.0 + tol) { return null; }
    if (lo > 1.0 + tol || hi < -1.0 - tol) {
      throw fail("input", "joint 1 has no position at which the chain closes");
    }
    var tMin = interiorAngle(Math.abs(r - s), p, q) * (180 / Math.PI);
    var tMax = interiorAngle(r + s, p, q) * (180 / Math.PI);
    if (tMin <= 0.0 && tMax >= 180.0) { return [[-180.0, 180.0]]; }
    if (tMin <= 0.0) { return [[-tMax, tMax]]; }
    if (tMax >= 180.0) { return [[tMin, 360.0 - tMin]]; }
    return [[-tMax, -tMin], [tMin, tMax]];
  }

  function wrap360(x) {
    if (0.0 <= x && x < 360.0) { return x; }
    var r = x % 360.0;
    if (r !== 0 && r < 0) { r += 360.0; }
    if (r === 0) { r = 0.0; }
    return r >= 360.0 ? r - 360.0 : r;
  }

  // fourbar.kinematics.position: _p_plus_qc, _excess_one, _apex_one, pose_one (driver 1)
  function pPlusQc(p, q, c, s) {
    return c > 0 ? (p + q) - q * (s * s) / (1.0 + c) : (p - q) + q * (s * s) / (1.0 - c);
  }

  function excess(d2, r1, r2, scale) {
    var s = r1 + r2, t = Math.abs(r1 - r2), tol = K.FLAT_TOL * scale;
    var f1 = s * s - d2, f2 = d2 - t * t;
    return {
      f1: f1, f2: f2,
      flat: f1 <= tol * (2.0 * s - tol) || f2 <= tol * (2.0 * t + tol),
      out: f1 < -tol * (2.0 * s + tol) || f2 < -tol * Math.max(2.0 * t - tol, 0.0)
    };
  }

  function apex(px, py, r1, qx, qy, r2, side, scale, dx) {
    var dy = qy - py;
    var d2 = dx * dx + dy * dy;
    if (d2 <= (K.REL_TOL * scale) * (K.REL_TOL * scale)) {
      throw fail("singular", "two joints coincide at this driving angle: the pose is not " +
                 "determined");
    }
    var e = excess(d2, r1, r2, scale);
    if (e.out) { throw fail("out-of-range", "the chain cannot close at this driving angle"); }
    var inv = 0.5 / d2;
    var g = e.flat ? 0.0 : Math.sqrt(e.f1 * e.f2) * (side * inv);
    var k = (r1 * r1 - r2 * r2 + d2) * inv;
    return [px + k * dx - g * dy, py + k * dy + g * dx, e.flat];
  }

  function poseOne(u, th, sigma) {
    var a1 = u[0], a2 = u[1], a3 = u[2], a4 = u[3];
    var scale = a1 + a2 + a3 + a4;
    var c = Math.cos(th), s = Math.sin(th);
    var bx = a1 * c, by = a1 * s;
    var dx = a4 - bx;
    if (dx * dx + by * by < K.SHORT_BASE * scale * scale) { dx = pPlusQc(a4, -a1, c, s); }
    var ap = apex(bx, by, a2, a4, 0.0, a3, -sigma, scale, dx);
    var cx = ap[0], cy = ap[1], toggle = ap[2];
    var d2 = dx * dx + by * by;
    var fold = toggle && excess(d2, a1, a4, scale).flat;
    var t4 = Math.atan2(cy, cx - a4);
    var phi = Math.atan2(cy - by, cx - bx);
    var out = [th, phi - th, t4 - phi + Math.PI, t4];
    for (var i = 0; i < 4; i++) { out[i] = out[i] - TWO_PI * Math.floor(out[i] * (1.0 / TWO_PI)); }
    return {th: out, pts: [bx, by, cx, cy], toggle: toggle, fold: fold};
  }

  function modeSign(mode) {
    if (mode === undefined || mode === null || mode === "minus" || mode === -1 || mode === "-") {
      return -1;
    }
    if (mode === "plus" || mode === 1 || mode === "+") { return 1; }
    throw fail("input", "unknown assembly mode " + JSON.stringify(mode) + ": use 'minus' or 'plus'");
  }

  function number(name, x, dflt, limit) {
    if (x === undefined || x === null) { return dflt; }
    var v = Number(x);
    if (typeof x === "boolean" || !finite(v)) { throw fail("input", name + " must be a finite number"); }
    if (limit !== undefined && Math.abs(v) > limit) {
      throw fail("input", "|" + name + "| must be at most " + limit);
    }
    return v;
  }

  function halfAngle(t) {
    if (t === 180.0) { return Infinity; }
    if (t === 90.0) { return 1.0; }
    if (t === 270.0) { return -1.0; }
    return Math.tan(t * RAD / 2.0);
  }

  function json(x) { return (typeof x === "number" && !isFinite(x)) ? null : x; }

  function ratioTable(m, zero) {
    var out = {};
    var any = zero[0] || zero[1] || zero[2] || zero[3];
    K.PAIRS.forEach(function (p) {
      var i = p[0] - 1, j = p[1] - 1, mi = m[i], mj = m[j], r;
      if (!any) { r = mi / mj; }
      else if (zero[j]) { r = zero[i] ? NaN : copysign(Infinity, mi * (mj || 1.0)); }
      else { r = zero[i] ? 0.0 : mi / mj; }
      out[p[0] + "/" + p[1]] = r;
    });
    return out;
  }

  function unitLine(p, q) {
    var d = lineDirection(p[0], p[1], p[2], q[0], q[1], q[2]);
    var dx = d[0], dy = d[1];
    if (dx < 0 || (dx === 0 && dy < 0)) { dx = -dx; dy = -dy; }
    var n = Math.hypot(dx, dy);
    return [dx / n, dy / n];
  }

  // fourbar.kinematics.centres.kennedy_distances, scaled back to the linkage's units
  function kennedy(hom, size) {
    var out = {};
    Object.keys(K.KENNEDY_LINES).forEach(function (name) {
      var pts = K.KENNEDY_LINES[name][0];
      var u = unitLine(hom[pts[1]], hom[pts[2]]);
      var t = {};
      pts.forEach(function (x) {
        var p = hom[x];
        t[x] = p[2] !== 0.0 ? p[0] / p[2] * u[0] + p[1] / p[2] * u[1] : null;
      });
      var d = {};
      pts.forEach(function (x) {
        pts.forEach(function (y) {
          if (x !== y) { d[x + y] = (t[x] === null || t[y] === null) ? null : (t[y] - t[x]) * size; }
        });
      });
      out[name] = d;
    });
    return out;
  }

  // fourbar.kinematics.centres.collineation_axis, its point scaled back
  function collineation(hom, size) {
    var p = hom.P13, q = hom.P24, point, dx, dy;
    if (p[2] === 0.0 && q[2] === 0.0) { return null; }
    if (p[2] === 0.0 || q[2] === 0.0) {
      var fin = p[2] === 0.0 ? q : p, inf = p[2] === 0.0 ? p : q;
      dx = inf[0]; dy = inf[1];
      point = [fin[0] / fin[2], fin[1] / fin[2]];
    } else {
      point = [p[0] / p[2], p[1] / p[2]];
      dx = q[0] / q[2] - point[0]; dy = q[1] / q[2] - point[1];
    }
    var n = Math.hypot(dx, dy);
    if (n === 0.0) { return null; }
    if (dx < 0 || (dx === 0 && dy < 0)) { dx = -dx; dy = -dy; }
    return {point: [point[0] * size, point[1] * size], direction: [dx / n, dy / n]};
  }

  function tidy(x) { return x + 0.0; }

  // The pose, rates and flags of fourbar.analyze(Linkage(*a), theta1, 1, mode, omega1, alpha1)
  function solve(o) {
    var a = lengths(o.a);
    var sigma = modeSign(o.mode);
    var t = wrap360(number("theta1", o.theta1, undefined));
    if (t === undefined) { throw fail("input", "theta1 is required"); }
    var w = number("omega1", o.omega1, 1.0, K.MAX_RATE);
    var al = number("alpha1", o.alpha1, 0.0, K.MAX_RATE * K.MAX_RATE);
    var size = a[0] + a[1] + a[2] + a[3];
    var u = [a[0] / size, a[1] / size, a[2] / size, a[3] / size];
    var pose;
    try {
      pose = poseOne(u, t * RAD, sigma);
    } catch (e) {
      if (e.kind === "out-of-range") {
        var rom = range(a);
        e.range = rom;
        e.message = "theta1 outside the range of motion: it must lie in " + (rom || []).map(
          function (r) { return "[" + r[0].toFixed(4) + ", " + r[1].toFixed(4) + "]"; }
        ).join(" or ") + " deg";
      }
      throw e;
    }
    var th = pose.th, pts = pose.pts;
    var deg = th.map(function (x) { return x * DEG < 360.0 ? x * DEG : 0.0; });
    deg[0] = t;
    var m = basis(u[0], u[1], u[2], u[3], th[0], th[1], th[2], th[3]);
    var zero = [Math.abs(m[0]) <= K.REST_TOL * (u[1] * u[2]),
                Math.abs(m[1]) <= K.REST_TOL * (u[2] * u[3]),
                Math.abs(m[2]) <= K.REST_TOL * (u[0] * u[3]),
                Math.abs(m[3]) <= K.REST_TOL * (u[0] * u[1])];
    zero[0] = zero[0] || pose.toggle;
    var flags = [], om, acc, jerk = null, p1 = null, p2 = null;
    if (pose.fold) {
      flags.push("change-point");
      om = [w, NaN, NaN, NaN];
      acc = [al, NaN, NaN, NaN];
    } else if (pose.toggle) {
      flags.push("dead-centre");
      var sg = m[0] !== 0 ? copysign(1.0, m[0]) : 1.0;
      om = m.map(function (mi, i) {
        return zero[i] || w === 0 ? NaN : copysign(Infinity, w * mi * sg);
      });
      acc = [NaN, NaN, NaN, NaN];
      om[0] = w; acc[0] = al;
    } else {
      var md = m[0], lam = w / md;
      om = [w, lam * m[1], lam * m[2], lam * m[3]];
      var n = nullVector(u[3], pts[0], pts[1], pts[2], pts[3]);
      p1 = [lam * n[0], lam * n[1], lam * n[2]];
      p2 = psi2(u[3], pts[0], pts[1], pts[2], pts[3], md, p1[0], p1[1], p1[2], al);
      acc = [al, p2[1] - p2[0], p2[2] - p2[1], p2[2]];
      if (o.jerk !== undefined) {
        var p3 = psi3(u[3], pts[0], pts[1], pts[2], pts[3], md, p1[0], p1[1], p1[2],
                      p2[0], p2[1], p2[2], o.jerk);
        jerk = [o.jerk, p3[1] - p3[0], p3[2] - p3[1], p3[2]];
      }
      if (zero[1] || zero[2] || zero[3]) {
        om = om.map(function (x, i) { return zero[i] && i !== 0 ? 0.0 : x; });
      }
    }
    var c = centres(u[3], pts[0], pts[1], pts[2], pts[3]);
    var hom = {P12: [pts[0], pts[1], 1.0], P14: [0.0, 0.0, 1.0], P23: [pts[2], pts[3], 1.0],
               P34: [u[3], 0.0, 1.0]};
    var lines = {P13: [c.slice(0, 3), c.slice(3, 6), c.slice(6, 9)],
                 P24: [c.slice(9, 12), c.slice(12, 15), c.slice(15, 18)]};
    var icv = {P12: [tidy(pts[0] * size), tidy(pts[1] * size)], P13: null, P14: [0.0, 0.0],
               P23: [tidy(pts[2] * size), tidy(pts[3] * size)], P24: null,
               P34: [u[3] * size, 0.0]};
    ["P13", "P24"].forEach(function (name) {
      var l = lines[name][0], g = lines[name][1], p = lines[name][2].slice();
      if (Math.abs(p[2]) <= K.PARALLEL_TOL * (Math.hypot(l[0], l[1]) * Math.hypot(g[0], g[1]))) {
        p[2] = 0.0;
      }
      hom[name] = p;
      if (p[2] === 0.0) {
        if (!pose.fold) { flags.push(name + "-at-infinity"); }
      } else {
        icv[name] = [tidy(p[0] / p[2] * size), tidy(p[1] / p[2] * size)];
      }
    });
    var ratios = pose.fold ? null : ratioTable(m, zero);
    var cp = null;
    if (o.coupler !== undefined && o.coupler !== null) {
      var uv = couplerUV(o.coupler, size, Infinity);  // analyze takes any finite point
      // psi2 = theta1 + theta2 is the coupler's absolute angle: its rate and acceleration
      var wc = pose.fold || pose.toggle ? NaN : p1[1], alc = pose.fold || pose.toggle ? NaN : p2[1];
      var q = couplerPoint(u[1], pts[0], pts[1], pts[2], pts[3], uv[0] / size, uv[1] / size,
                           w, wc, al, alc);
      var sing = pose.fold || pose.toggle;
      cp = {uv: uv, xy: [tidy(q[0] * size), tidy(q[1] * size)],
            v: sing ? [NaN, NaN] : [q[2] * size, q[3] * size],
            a: sing ? [NaN, NaN] : [q[4] * size, q[5] * size]};
    }
    return {a: a, sigma: sigma, size: size, unit: u, deg: deg, th: th, pts: pts, m: m,
            om: om, acc: acc, jerk: jerk, icv: icv, hom: hom, ratios: ratios, flags: flags,
            toggle: pose.toggle, fold: pose.fold, coupler: cp};
  }

  // the coupler point's checks (fourbar.kinematics.extras.pose_extras, fourbar.coupler_curve)
  function couplerUV(c, size, reach) {
    if (!Array.isArray(c) || c.length !== 2) {
      throw fail("input", "coupler must be [u, v], a point in the coupler's frame");
    }
    var uv = [number("coupler u", c[0], undefined), number("coupler v", c[1], undefined)];
    if (uv[0] === undefined || uv[1] === undefined) {
      throw fail("input", "the coupler point's coordinates must be finite numbers");
    }
    if (Math.abs(uv[0]) > reach * size || Math.abs(uv[1]) > reach * size) {
      throw fail("input", "the coupler point is more than " + K.MAX_REACH +
                 " times the linkage's size from P12: give a point nearer the coupler");
    }
    return uv;
  }

  // The coupler curve over the whole motion: per mode and range interval one polyline
  // [[x, y], ...] (a rocker's interval through theta1 = c - h cos(s), dense at its dead
  // centres; a crank's closed from -180 to 180 deg), split where the pose is undetermined,
  // so that no line joins points across a gap.
  function couplerCurve(aIn, c, n) {
    var a = lengths(aIn);
    var size = a[0] + a[1] + a[2] + a[3];
    var uv = couplerUV(c, size, K.MAX_REACH);  // as `fourbar curve`
    var un = [a[0] / size, a[1] / size, a[2] / size, a[3] / size];
    var steps = Math.max(8, Math.min(20000, Math.round(Number(n) || 720)));
    var rom = range(a);
    var out = [];
    K.MODES.forEach(function (mode) {
      var sigma = mode === "minus" ? -1 : 1;
      (rom === null ? [null] : rom).forEach(function (r) {
        var pts = [];
        var flush = function () { if (pts.length > 1) { out.push({mode: mode, points: pts}); } pts = []; };
        for (var k = 0; k <= steps; k++) {
          var t = r === null ? -Math.PI + TWO_PI * k / steps
            : 0.5 * (r[0] + r[1]) * RAD - 0.5 * (r[1] - r[0]) * RAD * Math.cos(Math.PI * k / steps);
          var pose;
          try { pose = poseOne(un, t, sigma); } catch (e) { flush(); continue; }
          var p = pose.pts;
          var q = couplerPoint(un[1], p[0], p[1], p[2], p[3], uv[0] / size, uv[1] / size,
                               0, 0, 0, 0);
          pts.push([q[0] * size, q[1] * size]);
        }
        flush();
      });
    });
    return {uv: uv, branches: out};
  }

  function analyze(o) {
    var s = solve(o);
    var keyed = function (xs) {
      return {"1": json(xs[0]), "2": json(xs[1]), "3": json(xs[2]), "4": json(xs[3])};
    };
    var ratios = {};
    K.PAIRS.forEach(function (p) {
      var k = p[0] + "/" + p[1];
      ratios[k] = s.ratios === null ? null : json(s.ratios[k]);
    });
    var out = {
      linkage: s.a.slice(),
      grashof: grashof(s.a),
      driver: 1,
      mode: s.sigma < 0 ? "minus" : "plus",
      theta: keyed(s.deg),
      v: keyed(s.deg.map(halfAngle)),
      ratios: ratios,
      icv: s.icv,
      kennedy: kennedy(s.hom, s.size),
      collineation_axis: collineation(s.hom, s.size),
      omega: keyed(s.om),
      alpha: keyed(s.acc),
      flags: s.flags
    };
    if (s.coupler) {
      out.coupler = {uv: s.coupler.uv.slice(), xy: s.coupler.xy.slice(),
                     v: s.coupler.v.map(json), a: s.coupler.a.map(json)};
    }
    return out;
  }

  // ---- extrema: sign changes of generated derivatives along each branch, then bisection ----
  var SAMPLES = 1536;

  function toHalfOpen(d) {  // degrees into (-180, 180]
    var x = d % 360.0;
    if (x <= -180.0) { x += 360.0; }
    if (x > 180.0) { x -= 360.0; }
    return x;
  }

  // A branch of one mode: theta1 = c - h cos(v) (v in [0, pi]) on a rocker's interval, which
  // keeps the toggles at the ends; theta1 = v on a crank (v in (-pi, pi]).
  function branches(a) {
    var rom = range(a);
    if (rom === null) { return [{crank: true, lo: -Math.PI, hi: Math.PI}]; }
    return rom.map(function (r) {
      var lo = r[0] * RAD, hi = r[1] * RAD;
      return {crank: false, c: 0.5 * (lo + hi), h: 0.5 * (hi - lo), lo: 0.0, hi: Math.PI};
    });
  }

  function theta1Of(br, v) { return br.crank ? v : br.c - br.h * Math.cos(v); }

  // conditions: [theta4'' (ratio extrema), by - cy (unit ratio), theta4''' (alpha4 extrema)]
  function conditions(a, sigma, t1) {
    var s;
    try { s = solve({a: a, theta1: t1 * DEG, mode: sigma, omega1: 1.0, alpha1: 0.0, jerk: 0.0}); }
    catch (e) { return null; }
    if (s.toggle || s.fold || s.jerk === null) { return null; }
    return [s.acc[3], s.pts[1] - s.pts[3], s.jerk[3], s];
  }

  function bisect(a, sigma, br, k, v0, v1, g0) {
    for (var it = 0; it < 80 && v1 - v0 > 1e-15 * Math.max(1.0, Math.abs(v0)); it++) {
      var vm = 0.5 * (v0 + v1);
      if (vm <= v0 || vm >= v1) { break; }
      var c = conditions(a, sigma, theta1Of(br, vm));
      if (c === null) { break; }
      if ((c[k] > 0) === (g0 > 0) && c[k] !== 0) { v0 = vm; g0 = c[k]; } else { v1 = vm; }
    }
    return 0.5 * (v0 + v1);
  }

  function extrema(aIn, omega1) {
    var a = lengths(aIn);
    var w = number("omega1", omega1, 1.0);
    if (w === 0 || Math.abs(w) > 1e100) {
      throw fail("input", "omega1 must be a finite, non-zero rate of at most 1e100 rad/s");
    }
    var size = a[0] + a[1] + a[2] + a[3];
    var modes = K.MODES.map(function (mode) {
      var sigma = mode === "minus" ? -1 : 1;
      var found = [[], [], []];
      branches(a).forEach(function (br) {
        var vs = [], gs = [];
        for (var i = 0; i < SAMPLES; i++) {
          var v = br.crank ? br.lo + (br.hi - br.lo) * i / SAMPLES
                           : br.lo + (br.hi - br.lo) * (i + 0.5) / SAMPLES;
          vs.push(v);
          gs.push(conditions(a, sigma, theta1Of(br, v)));
        }
        if (br.crank) { vs.push(br.hi); gs.push(gs[0]); }
        for (var i2 = 0; i2 + 1 < vs.length; i2++) {
          var g0 = gs[i2], g1 = gs[i2 + 1];
          if (g0 === null || g1 === null) { continue; }
          for (var k = 0; k < 3; k++) {
            if ((g0[k] > 0) !== (g1[k] > 0) && g0[k] !== 0 && !(g1[k] === 0 && i2 + 2 < vs.length)) {
              var vr = bisect(a, sigma, br, k, vs[i2], vs[i2 + 1], g0[k]);
              var dir = g1[k] > g0[k] ? 1 : -1;
              found[k].push({t1: theta1Of(br, vr), rising: dir > 0});
            }
          }
        }
      });
      var rows = found.map(function (list, k) {
        return list.filter(function (f) { return conditions(a, sigma, f.t1) !== null; }).map(function (f) {
          var s = conditions(a, sigma, f.t1)[3];
          var t1 = toHalfOpen(f.t1 * DEG);
          if (k === 0) {
            var p13 = s.hom.P13;
            return {theta1: t1, ratio: s.om[3], P13: p13[2] !== 0.0 ? p13[0] / p13[2] * size : null,
                    kind: f.rising ? "min" : "max"};
          }
          if (k === 1) { return {theta1: t1, theta4: s.deg[3] % 360.0}; }
          return {theta1: t1, omega4: s.om[3] * w, alpha4: s.acc[3] * w * w,
                  kind: f.rising ? "min" : "max"};
        }).sort(function (x, y) { return x.theta1 - y.theta1; });
      });
      return {mode: mode, ratio_extrema: rows[0], unit_ratio: rows[1], alpha4_extrema: rows[2],
              notes: [], constant_ratio: []};
    });
    return {linkage: a.slice(), omega1: w, modes: modes, special: null};
  }

  root.FourbarKernel = {
    version: K.VERSION,
    analyze: analyze,
    grashof: grashof,
    range: range,
    extrema: extrema,
    couplerCurve: couplerCurve,
    FLAG_DOC: K.FLAG_DOC,
    constants: K,
    // for the explorer's drawing: the solved pose in unit lengths (not part of the stable API)
    _solve: solve
  };

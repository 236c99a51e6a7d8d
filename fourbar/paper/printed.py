"""The paper's equations and table cells exactly as printed (typos kept), transcribed as data.

Source: Hayes, Rotzoll, Iraei, Nichol, Bucciol, "Algebraic Differential Kinematics of Planar 4R
Linkages" (2021). Nothing here is trusted: [`fourbar.paper.verify`][fourbar.paper.verify] checks
every entry.

Each equation entry has ``lhs`` and ``rhs`` as sympy-parsable strings in the names of
`fourbar.symbolic.symbols` (``vd1`` = dotted v_1, ``thd1`` = dotted theta_1, ``th2abs`` =
the paper's theta'_2, ``pm`` = the +- sign, ``d_P13P14`` = directed distance, generic index
``v_i``/``vdot_i``/``thetadot_i``...), ``latex`` (the printed LaTeX) and ``note`` (what the
transcription had to interpret). An equation printed as a bare expression has ``rhs = "0"``.
"""

from __future__ import annotations

from typing import Any

_X22 = ("a1*(a3*v1**2*v4 - a3*v1*v4**2 + a4*v1*v4**2 + a3*v1 - a3*v4 + a4*v1)"
        "/(a1*v1*v4**2 - a3*v1**2*v4 + a1*v1 - a3*v4)")


def _e(lhs: str, rhs: str, latex: str, note: str = "") -> dict[str, str]:
    return {"lhs": lhs, "rhs": rhs, "latex": latex, "note": note}


EQUATIONS: dict[str, dict[str, str]] = {
    "eq1": _e("k1 + k2*cos(th4) - k3*cos(th1)", "cos(th4 - th1)",
              r"k_1 + k_2 \cos \theta_4 - k_3 \cos \theta_1 = "
              r"\cos \left(\theta_4 - \theta_1\right)"),
    "eq2": _e("(k1, k2, k3)", "((a1**2 - a2**2 + a3**2 + a4**2)/(2*a1*a3), a4/a1, a4/a3)",
              r"k_1 = \frac{a_1^2 - a_2^2 + a_3^2 + a_4^2}{2a_1a_3}, \quad k_2 = \frac{a_4}{a_1},"
              r" \quad k_3 = \frac{a_4}{a_3}"),
    "eq3": _e("k1*cos(th2abs) + k4*cos(th1) + k5", "cos(th1 - th2abs)",
              r"k_1 \cos \theta'_2 + k_4 \cos \theta_1 + k_5 = \cos (\theta_1 - \theta'_2)",
              "k1 read with the definition of Eq. (2), as the text says only k4, k5 are new."),
    "eq4": _e("(k4, k5)", "(a4/a2, (a3**2 - a1**2 - a2**2 - a4**2)/(2*a1*a2))",
              r"k_4 = \frac{a_4}{a_2}, \quad k_5 = \frac{a_3^2 - a_1^2 - a_2^2 - a_4^2}{2a_1 a_2}"),
    "coef": _e("(A1, A2, B1, B2, C1, C2, D1, D2)",
               "(a1 - a2 - a3 + a4, a1 + a2 - a3 + a4, a1 - a2 + a3 + a4, a1 + a2 + a3 + a4, "
               "a1 - a2 + a3 - a4, a1 + a2 + a3 - a4, a1 + a2 - a3 - a4, a1 - a2 - a3 - a4)",
               r"A = A_1 A_2 = (a_1 - a_2 - a_3 + a_4)(a_1 + a_2 - a_3 + a_4),\ "
               r"B = B_1 B_2 = (a_1 - a_2 + a_3 + a_4)(a_1 + a_2 + a_3 + a_4),\ "
               r"C = C_1 C_2 = (a_1 - a_2 + a_3 - a_4)(a_1 + a_2 + a_3 - a_4),\ "
               r"D = D_1 D_2 = (a_1 + a_2 - a_3 - a_4)(a_1 - a_2 - a_3 - a_4)"),
    "eq5": _e("A*v1**2*v4**2 + B*v1**2 + C*v4**2 - 8*a1*a3*v1*v4 + D", "0",
              r"Av_1^2v_4^2 + Bv_1^2 + Cv_4^2 - 8a_1a_3v_1v_4 + D = 0"),
    "eq6": _e("A1*B1*v1**2*v2**2 + A2*B2*v1**2 + C1*D2*v2**2 + 8*a2*a4*v1*v2 + C2*D1", "0",
              r"A_1B_1v_1^2v_2^2 + A_2B_2v_1^2 + C_1D_2v_2^2 + 8a_2a_4v_1v_2 + C_2D_1 = 0"),
    "eq7": _e("A2*B1*v1**2*v3**2 + A1*B2*v1**2 + C1*D1*v3**2 + C2*D2", "0",
              r"A_2 B_1 v_1^2 v_3^2 + A_1 B_2 v_1^2 + C_1 D_1 v_3^2 + C_2 D_2 = 0"),
    "eq8": _e("B1*C1*v2**2*v3**2 + A1*D2*v2**2 + A2*D1*v3**2 - 8*a1*a3*v2*v3 + B2*C2", "0",
              r"B_1C_1v_2^2v_3^2 + A_1D_2v_2^2 + A_2D_1v_3^2 - 8a_1a_3v_2v_3 + B_2C_2 = 0"),
    "eq9": _e("A1*C1*v2**2*v4**2 + B1*D2*v2**2 + A2*C2*v4**2 + B2*D1", "0",
              r"A_1 C_1 v_2^2 v_4^2 + B_1 D_2 v_2^2 + A_2 C_2 v_4^2 + B_2 D_1 = 0"),
    "eq10": _e("A2*C1*v3**2*v4**2 + B1*D1*v3**2 + A1*C2*v4**2 - 8*a2*a4*v3*v4 + B2*D2", "0",
               r"A_2C_1v_3^2v_4^2 + B_1D_1v_3^2 + A_1C_2v_4^2 - 8a_2a_4v_3v_4 + B_2D_2 = 0"),
    "eq11": _e("((A*v4**2 + B)*v1 - 4*a1*a3*v4)*vd1 + ((A*v1**2 + C)*v4 - 4*a1*a3*v1)*vd4", "0",
               r"((Av_4^2+B)v_1-4a_1a_3v_4)\dot{v}_1+((Av_1^2+C)v_4-4a_1a_3v_1)\dot{v}_4",
               "Printed as an expression without '= 0'; the text says it equates to zero."),
    "eq12": _e("vd4/vd1", "-((A*v4**2 + B)*v1 - 4*a1*a3*v4)/((A*v1**2 + C)*v4 - 4*a1*a3*v1)",
               r"\frac{\dot{v}_4}{\dot{v}_1} = -\frac{(Av_4^2 + B)v_1 - 4a_1a_3v_4}"
               r"{(Av_1^2 + C)v_4 - 4a_1a_3v_1}"),
    "eq13": _e("vdot_i", "thetadot_i*(1 + v_i**2)/2",
               r"\dot{v}_i = \frac{\dot{\theta}_i (1 + v_i^2)}{2}"),
    "eq14": _e("thetadot_i", "2*vdot_i/(1 + v_i**2)",
               r"\dot{\theta}_i = \frac{2\dot{v}_i}{(1+v_i^2)}"),
    "eq15": _e("th4/thd1",
               "-((A*v4**2 + B)*v1 - 4*a1*a3*v4)*(1 + v1**2)"
               "/(((A*v1**2 + C)*v4 - 4*a1*a3*v1)*(1 + v4**2))",
               r"\frac{\theta_4}{\dot{\theta}_1} = "
               r"-\frac{((Av_4^2 + B)v_1 - 4a_1a_3v_4)(1 + v_1^2)}"
               r"{((Av_1^2 + C)v_4 - 4a_1a_3v_1)(1 + v_4^2)}",
               "Left side printed theta_4 / thetadot_1 (no dot on theta_4)."),
    "eq16": _e("vd2/vd1",
               "-((A1*B1*v2**2 + A2*B2)*v1 + 4*a2*a4*v2)/((A1*B1*v1**2 + C1*D2)*v2 + 4*a2*a4*v1)",
               r"\frac{\dot{v}_2}{\dot{v}_1} = -\frac{(A_1B_1v_2^2 + A_2B_2)v_1 + 4a_2a_4v_2}"
               r"{(A_1B_1v_1^2 + C_1D_2)v_2 + 4a_2a_4v_1}"),
    "eq17": _e("vd3/vd1", "-((A2*B1*v3**2 + A1*B2)*v1)/((A2*B1*v1**2 + C1*D1)*v3)",
               r"\frac{\dot{v}_3}{\dot{v}_1} = -\frac{(A_2B_1v_3^2 + A_1B_2)v_1}"
               r"{(A_2B_1v_1^2 + C_1D_1)v_3}"),
    "eq18": _e("vd3/vd2",
               "-((B1*C1*v3**2 + A1*D2)*v2 - 4*a2*a4*v3)/((B1*C1*v2**2 + A2*D1)*v3 - 4*a2*a4*v2)",
               r"\frac{\dot{v}_3}{\dot{v}_2} = -\frac{(B_1C_1v_3^2 + A_1D_2)v_2 - 4a_2a_4v_3}"
               r"{(B_1C_1v_2^2 + A_2D_1)v_3 - 4a_2a_4v_2}"),
    "eq19": _e("vd4/vd2", "-((A1*C1*v4**2 + B1*D2)*v2)/((A1*C1*v2**2 + A2*C2)*v4)",
               r"\frac{\dot{v}_4}{\dot{v}_2} = -\frac{(A_1C_1v_4^2 + B_1D_2)v_2}"
               r"{(A_1C_1v_2^2 + A_2C_2)v_4}"),
    "eq20": _e("vd4/vd3",
               "-((A2*C1*v4**2 + B1*D1)*v3 - 4*a2*a4*v4)/((A2*C1*v3**2 + A1*C2)*v4 - 4*a2*a4*v3)",
               r"\frac{\dot{v}_4}{\dot{v}_3} = -\frac{(A_2C_1v_4^2 + B_1D_1)v_3 - 4a_2a_4v_4}"
               r"{(A_2C_1v_3^2 + A_1C_2)v_4 - 4a_2a_4v_3}"),
    "eq21": _e("th4/thd1", "d_P13P14/(d_P13P14 + d_P14P34)",
               r"\frac{\theta_4}{\dot{\theta}_1} = \frac{d_{P_{13}P_{14}}}"
               r"{d_{P_{13}P_{14}} + d_{P_{14}P_{34}}}",
               "Left side printed theta_4 / thetadot_1 (no dot on theta_4)."),
    "eq22": _e("thd4/thd1", f"({_X22})/({_X22} + a4)",
               r"\frac{\left(\frac{a_1(a_3v_1^2v_4-a_3v_1v_4^2+a_4v_1v_4^2+a_3v_1-a_3v_4+a_4v_1)}"
               r"{a_1v_1v_4^2-a_3v_1^2v_4+a_1v_1-a_3v_4}\right)}{\left(\frac{a_1(a_3v_1^2v_4-"
               r"a_3v_1v_4^2+a_4v_1v_4^2+a_3v_1-a_3v_4+a_4v_1)}{a_1v_1v_4^2-a_3v_1^2v_4+a_1v_1-"
               r"a_3v_4}+a_4\right)}",
               "Printed without a left side; the text equates it to Eqs. (15) and (21)."),
    "eq24": _e("thd1/thd2", "d_P24P12/(d_P24P12 + d_P12P14)",
               r"\frac{\dot{\theta}_1}{\dot{\theta}_2} = \frac{d_{P_{24}P_{12}}}"
               r"{d_{P_{24}P_{12}} + d_{P_{12}P_{14}}}"),
    "eq25": _e("th3/thd2", "d_P13P12/(d_P13P12 + d_P12P23)",
               r"\frac{\theta_3}{\dot{\theta}_2} = \frac{d_{P_{13}P_{12}}}"
               r"{d_{P_{13}P_{12}} + d_{P_{12}P_{23}}}",
               "Left side printed theta_3 / thetadot_2 (no dot on theta_3)."),
    "eq26": _e("thd4/thd3", "d_P24P23/(d_P24P23 + d_P23P34)",
               r"\frac{\dot{\theta}_4}{\dot{\theta}_3} = \frac{d_{P_{24}P_{23}}}"
               r"{d_{P_{24}P_{23}} + d_{P_{23}P_{34}}}"),
    "eq27": _e("thd3/thd1",
               "-((A2*B1*v3**2 + A1*B2)*v1)*(1 + v1**2)/(((A2*B1*v1**2 + C1*D1)*v3)*(1 + v3**2))",
               r"\frac{\dot{\theta}_3}{\dot{\theta}_1} = "
               r"-\frac{((A_2B_1v_3^2 + A_1B_2)v_1)(1+v_1^2)}"
               r"{((A_2B_1v_1^2 + C_1D_1)v_3)(1+v_3^2)}"),
    "eq28": _e("partialdot4/partialdot2",
               "-((A1*C1*v4**2 + B1*D2)*v2)*(1 + v2**2)/(((A1*C1*v2**2 + A2*C2)*v4)*(1 + v4**2))",
               r"\frac{\dot{\partial}_4}{\dot{\partial}_2} = -\frac{((A_1C_1v_4^2 + B_1D_2)v_2)"
               r"(1+v_2^2)}{((A_1C_1v_2^2 + A_2C_2)v_4)(1+v_4^2)}",
               "Left side printed with a dotted partial sign in place of thetadot."),
    "eq31": _e("P13",
               "a1*(a3*v1**2*v4 + (a4 - a3)*v1*v4**2 + (a3 + a4)*v1 - a3*v4)"
               "/(a1*v1*v4**2 - a3*v1**2*v4 + a1*v1 - a3*v1)",
               r"P_{13} = \frac{a_1(a_3v_1^2v_4 + (a_4 - a_3)v_1v_4^2 + (a_3 + a_4)v_1 - a_3v_4)}"
               r"{a_1v_1v_4^2 - a_3v_1^2v_4 + a_1v_1 - a_3v_1}"),
    "eq33": _e("th1 + th2", "2*pi", r"\theta_1 + \theta_2 = 2\pi"),
    "eq34": _e("v1 + v2", "0", r"v_1 + v_2 = 0"),
    "eq35": _e("v2",
               "(-4*a2*a4*v1 + pm*sqrt((A1*B1*v1**2 + C2*D2)*(A2*B1*v1**2 + A1*C1)))"
               "/(A1*B1*v1**2 + C1*D2)",
               r"v_2 = \frac{-4a_2a_4v_1 \pm \sqrt{((A_1B_1v_1^2 + C_2D_2)(A_2B_1v_1^2 + A_1C_1))}}"
               r"{A_1B_1v_1^2 + C_1D_2}"),
    "eq36": _e("a1*sin(th1) - a3*sin(th4)", "0", r"a_1 \sin \theta_1 - a_3 \sin \theta_4 = 0"),
    "eq37": _e("a1*2*v1/(1 + v1**2) - a3*2*v4/(1 + v4**2)", "0",
               r"a_1 \frac{2v_1}{1+v_1^2} - a_3 \frac{2v_4}{1+v_4^2} = 0"),
    "eq38": _e("v4", "(a3*(1 + v1**2) + pm*sqrt(a3**2*(v1**4 + 2*v1**2 + 1) - 4*a1*v1**2))"
               "/(2*a1*v1)",
               r"v_4 = \frac{a_3(1+v_1^2) \pm \sqrt{a_3^2(v_1^4+2v_1^2+1)-4a_1v_1^2}}{2a_1v_1}"),
    "eq40": _e("((A*v4**2 + B)*v1 - 4*a1*a3*v4)*vdd1 + ((A*v1**2 + C)*v4 - 4*a1*a3*v1)*vdd4"
               " + (A*v4**2 + B)*vd1**2 + (A*v1**2 + C)*vd4**2 + (4*A*v1*v4 - 8*a1*a3)*vd1*vd4",
               "0",
               r"((Av_4^2 + B)v_1 - 4a_1a_3v_4)\ddot{v}_1 + ((Av_1^2 + C)v_4 - 4a_1a_3v_1)"
               r"\ddot{v}_4 + (Av_4^2 + B)\dot{v}_1^2 + (Av_1^2 + C)\dot{v}_4^2 + (4Av_1v_4 - "
               r"8a_1a_3)\dot{v}_1\dot{v}_4", "Printed without '= 0'."),
    "eq41": _e("thetaddot_i", "2*vddot_i/(1 + v_i**2) - thetadot_i**2*v_i",
               r"\ddot{\theta}_{i} = \frac{2\ddot{v}_{i}}{(1+v_{i}^{2})} - "
               r"\dot{\theta}_{i}^{2}v_{i}"),
    "eq42": _e("((A1*B1*v2**2 + A2*B2)*v1 + 4*a2*a4*v2)*vdd1"
               " + ((A1*B1*v1**2 + C1*D2)*v2 + 4*a2*a4*v1)*vdd2"
               " + (A1*B1*v2**2 + A2*B2)*vd1**2 + (A1*B1*v1**2 + C1*D2)*vd2**2"
               " + (4*A1*B1*v1*v2 + 8*a2*a4)*vd1*vd2", "0",
               r"((A_1B_1v_2^2 + A_2B_2)v_1 + 4a_2a_4v_2)\ddot{v}_1 + ((A_1B_1v_1^2 + C_1D_2)v_2 +"
               r" 4a_2a_4v_1)\ddot{v}_2 + (A_1B_1v_2^2 + A_2B_2)\dot{v}_1^2 + (A_1B_1v_1^2 + "
               r"C_1D_2)\dot{v}_2^2 + (4A_1B_1v_1v_2 + 8a_2a_4)\dot{v}_1\dot{v}_2",
               "Printed without '= 0'."),
    "eq43": _e("(A2*B1*v3**2 + A1*B2)*v1*vdd1 + (A2*B1*v1**2 + C1*D1)*v3*vdd3"
               " + (A2*B1*v3**2 + A1*B2)*vd1**2 + (A2*B1*v1**2 + C1*D1)*vd3**2"
               " + 4*A2*B1*v1*v3*vd1*vd3", "0",
               r"(A_2B_1v_3^2 + A_1B_2)v_1\ddot{v}_1 + (A_2B_1v_1^2 + C_1D_1)v_3\ddot{v}_3 + "
               r"(A_2B_1v_3^2 + A_1B_2)\dot{v}_1^2 + (A_2B_1v_1^2 + C_1D_1)\dot{v}_3^2 + "
               r"4A_2B_1v_1v_3\dot{v}_1\dot{v}_3", "Printed without '= 0'."),
    "eq44": _e("((B1*C1*v3**2 + A1*D2)*v2 - 4*a1*a3*v3)*vdd2"
               " + ((B1*C1*v2**2 + A2*D1)*v3 - 4*a1*a3*v2)*vdd3"
               " + (B1*C1*v3**2 + A2*D1)*vd2**2 + (B1*C1*v2**2 + A2*D1)*vd3**2"
               " + (4*B1*C1*v2*v3 - 8*a1*a3)*vd2*vd3", "0",
               r"((B_1C_1v_3^2 + A_1D_2)v_2 - 4a_1a_3v_3)\ddot{v}_2 + ((B_1C_1v_2^2 + A_2D_1)v_3 -"
               r" 4a_1a_3v_2)\ddot{v}_3 + (B_1C_1v_3^2 + A_2D_1)\dot{v}_2^2 + (B_1C_1v_2^2 + "
               r"A_2D_1)\dot{v}_3^2 + (4B_1C_1v_2v_3 - 8a_1a_3)\dot{v}_2\dot{v}_3",
               "Printed without '= 0'."),
    "eq45": _e("(A1*C1*v4**2 + B1*D2)*v2*vdd2 + (A1*C1*v2**2 + A2*C2)*v4*vdd4"
               " + (A1*C1*v4**2 + B1*D2)*vd2**2 + (A1*C1*v2**2 + A2*C2)*vd4**2"
               " + 4*A1*C1*v2*v4*vd2*vd4", "0",
               r"(A_1C_1v_4^2 + B_1D_2)v_2\ddot{v}_2 + (A_1C_1v_2^2 + A_2C_2)v_4\ddot{v}_4 + "
               r"(A_1C_1v_4^2 + B_1D_2)\dot{v}_2^2 + (A_1C_1v_2^2 + A_2C_2)\dot{v}_4^2 + "
               r"4A_1C_1v_2v_4\dot{v}_2\dot{v}_4", "Printed without '= 0'."),
    "eq46": _e("((A2*C1*v4**2 + B1*D1)*v3 + 4*a2*a4*v4)*vdd3"
               " + ((A2*C1*v3**2 + A1*C2)*v4 + 4*a2*a4*v3)*vdd4"
               " + (A2*C1*v4**2 + B1*D1)*vd3**2 + (A2*C1*v3**2 + A1*C2)*vd4**2"
               " + (4*A2*C1*v3*v4 + 8*a2*a4)*vd3*vd4", "0",
               r"((A_2C_1v_4^2 + B_1D_1)v_3 + 4a_2a_4v_4)\ddot{v}_3 + ((A_2C_1v_3^2 + A_1C_2)v_4 +"
               r" 4a_2a_4v_3)\ddot{v}_4 + (A_2C_1v_4^2 + B_1D_1)\dot{v}_3^2 + (A_2C_1v_3^2 + "
               r"A_1C_2)\dot{v}_4^2 + (4A_2C_1v_3v_4 + 8a_2a_4)\dot{v}_3\dot{v}_4",
               "Printed without '= 0'."),
}
"""The printed equations, keyed by id (``"coef"``: the A..D2 definitions under Eq. 5)."""

TABLE1: dict[str, float] = {
    "a1": 5, "a2": 6, "a3": 8, "a4": 2,
    "theta1": 45.0, "theta2": 308.0304, "theta3": 207.5141, "theta4": 20.5445,
    "d_P13P14": -32.4571, "d_P13P12": -29.1205, "d_P24P12": 6.6954, "d_P24P23": 11.4161,
}
"""Table I: the example configuration (lengths, degrees, directed distances)."""

TABLE2: dict[str, str] = {"condition1": "eq34", "condition2": "eq38"}
"""Table II: the two conditions (the same strings as Eqs. 34 and 38)."""

EQ23: dict[str, Any] = {"a": (7, 13, 8, 16), "theta1": 60.0, "theta4": 87.4498, "value": 0.6974}
"""Eq. (23): a = (7, 13, 8, 16), theta1 = 60 deg, theta4 = 87.4498 deg, ratio 0.6974."""

EQ29: list[dict[str, Any]] = [
    {"formula": "d_P13P14/(d_P13P14 + d_P14P34)", "value": 1.0657, "ratio": (4, 1),
     "lhs": "th4/thd1"},
    {"formula": "d_P24P12/(d_P24P12 + d_P14P12)", "value": -3.9492, "ratio": (1, 2),
     "lhs": "thd1/thd2"},
    {"formula": "d_P13P12/(d_P13P12 + d_P12P23)", "value": -1.2595, "ratio": (3, 2),
     "lhs": "thd3/thd2"},
    {"formula": "d_P24P23/(d_P24P23 + d_P23P34)", "value": 3.3419, "ratio": (4, 3),
     "lhs": "thd4/thd3"},
]
"""Eq. (29): formula, printed value, and the ratio it is said to equal (Table I config)."""

EQ30: dict[tuple[int, int], float] = {
    (4, 1): 1.0657, (3, 2): -1.2595, (1, 2): -3.9492, (4, 2): -4.2085, (3, 1): 0.3189,
    (4, 3): 3.3419,
}
"""Eq. (30): the six angular-velocity ratios at the Table I configuration, (num, den) -> value."""

EQ32: dict[str, int] = {"degree": 6, "roots": 6, "real_roots": 2, "complex_pairs": 2}
"""Eq. (32)'s claims."""

EQ39: dict[str, str] = {
    "crank-rocker": "thd1**2*a1*(a1 + a2)/(a2*a3)",
    "drag-link": "thd1**2*a4*(a2 + a4)/(a2*a3)",
    "latex": r"\ddot{\theta}_{4_{\max}} = \frac{\dot{\theta}_1^2 a_1}{a_2 a_3} (a_1 + a_2) "
             r"\text{ and } \frac{\dot{\theta}_1^2 a_4}{a_2 a_3} (a_2 + a_4)",
}
"""Eq. (39), Freudenstein's maximum output accelerations (cited by the paper)."""

TABLE3: list[dict[str, float]] = [
    {"theta1": -154.3136, "P13": -4.6987, "ratio": 0.7014},
    {"theta1": -11.7026, "P13": 4.6987, "ratio": 1.7411},
    {"theta1": 54.9004, "P13": float("inf"), "ratio": 1.0},
    {"theta1": -71.7900, "P13": float("inf"), "ratio": 1.0},
]
"""Table III (Table I lengths): the four critical input angles (deg), P13 and thetadot4/thetadot1.
"""

TABLE4: dict[str, Any] = {
    "thetadot1": 10.0,
    "rows": [
        {"theta1": 12.3685, "thetadot4": 14.7804, "thetaddot4": 96.1559},
        {"theta1": -39.4289, "thetadot4": 14.3701, "thetaddot4": -92.5833},
    ],
}
"""Table IV (Table I lengths, thetadot1 = 10 rad/s constant): extreme output accelerations."""

#!/usr/bin/env python3
"""Writes the NASA F-16 low-fidelity model (resources/models/f16, from /work/shared/data/f16)
in JSBSim and DAVE-ML form: resources/models/f16_jsbsim/ and resources/models/f16_daveml/.

The tables are copied cell for cell; the build-up is the data README's (NASA TP-1538 as
Stevens & Lewis), written in each format's own language. Run from the repository root:
    python3 scripts/make_f16_import_models.py
"""
import csv
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(ROOT, "resources", "models", "f16")


def read_grid(name):
    """(row nodes, column nodes, rows of values) of a NASA-layout CSV."""
    with open(os.path.join(SRC, name)) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header = rows[0]
    cols = [float(h.split("=")[1]) for h in header[1:]] if "=" in header[1] else header[1:]
    return [float(r[0]) for r in rows[1:]], cols, [[float(x) for x in r[1:]] for r in rows[1:]]


def fmt(x):
    return repr(float(x)) if float(x) != int(float(x)) else str(int(float(x)))


# Mass as the built-in file: W = 20,500 lbf at g = 32.17 ft/s^2 (Stevens & Lewis).
LBF, FT, LB = 4.4482216152605, 0.3048, 0.45359237
MASS_KG = 20500.0 * LBF / (32.17 * FT)
XCGR, CBAR, B, S = 0.35, 11.32, 30.0, 300.0
RP_IN = XCGR * CBAR * 12.0

alpha, de, cx0 = read_grid("cx_alpha_de.csv")
_, _, cm0 = read_grid("cm_alpha_de.csv")
_, _, cz0 = read_grid("cz_alpha.csv")
_, absbeta, cl0 = read_grid("cl_alpha_absbeta.csv")
_, _, cn0 = read_grid("cn_alpha_absbeta.csv")
_, beta, dlda = read_grid("dlda_alpha_beta.csv")
_, _, dldr = read_grid("dldr_alpha_beta.csv")
_, _, dnda = read_grid("dnda_alpha_beta.csv")
_, _, dndr = read_grid("dndr_alpha_beta.csv")
_, damping_names, damping = read_grid("damping_alpha.csv")
# sgn(beta) x table(|beta|) is written with JSBSim's sign (1 at beta = 0); the same
# value as the built-in's only because the |beta| = 0 column is zero.
assert all(r[0] == 0.0 for r in cl0) and all(r[0] == 0.0 for r in cn0)
DAMP = {n: [r[k] for r in damping] for k, n in enumerate(damping_names)}

# ---------------------------------------------------------------- JSBSim
def jsb_table(name, rows_prop, rows, values, cols_prop=None, cols=None, indent="      "):
    out = [f'{indent}<table name="{name}">',
           f'{indent}  <independentVar lookup="row">{rows_prop}</independentVar>']
    if cols_prop:
        out.append(f'{indent}  <independentVar lookup="column">{cols_prop}</independentVar>')
    out.append(f"{indent}  <tableData>")
    if cols_prop:
        out.append(f"{indent}           " + "  ".join(f"{fmt(c):>8}" for c in cols))
        for a, r in zip(rows, values):
            out.append(f"{indent}    {fmt(a):>6} " + "  ".join(f"{fmt(v):>8}" for v in r))
    else:
        for a, v in zip(rows, values):
            out.append(f"{indent}    {fmt(a):>6} {fmt(v):>8}")
    out += [f"{indent}  </tableData>", f"{indent}</table>"]
    return "\n".join(out)


def p(name):
    return f"<property>{name}</property>"


def v(x):
    return f"<value>{fmt(x)}</value>"


def fn(name, desc, *terms):
    body = "\n".join("        " + t if not t.startswith(" ") else t for t in terms)
    return (f'    <function name="{name}">\n      <description>{desc}</description>\n'
            f"      <product>\n{body}\n      </product>\n    </function>")


A, BD, MB = "aero/alpha-deg", "aero/beta-deg", "aero/mag-beta-deg"
QS = [p("aero/qbar-psf"), p("metrics/Sw-sqft")]


def damp(name, rate, length, col):
    lp = [p(length)] if length else []
    scale = "aero/ci2vel" if rate == "q" else "aero/bi2vel"
    return fn(f"aero/coefficient/{name}", f"{name} (cbar|b)/2V {rate} [NASA damping table, per rad]", *QS, *lp,
              p(scale), p(f"velocities/{rate}-aero-rad_sec"),
              jsb_table(name, A, alpha, DAMP[col], indent="        "))


jsb = ['<?xml version="1.0"?>',
       "<!-- NASA F-16 low-fidelity aerodynamics (TP-1538 / Stevens & Lewis) in JSBSim form;",
       "     written by scripts/make_f16_import_models.py from resources/models/f16. -->",
       "<aerodynamics>",
       "  <!-- Control normalisations of the build-up, reused by several coefficients. -->",
       '  <function name="aero/f16/dail">\n    <quotient>' + p("fcs/left-aileron-pos-deg") + v(20) + "</quotient>\n  </function>",
       '  <function name="aero/f16/drdr">\n    <quotient>' + p("fcs/rudder-pos-deg") + v(30) + "</quotient>\n  </function>",
       '  <axis name="X">',
       fn("aero/coefficient/CX0", "CX0(alpha, el)", *QS,
          jsb_table("CX0", A, alpha, cx0, "fcs/elevator-pos-deg", de, indent="        ")),
       damp("CXq", "q", None, "CXq"),
       "  </axis>",
       '  <axis name="Y">',
       fn("aero/coefficient/CYb", "-0.02 beta[deg]", *QS, v(-0.02), p(BD)),
       fn("aero/coefficient/CYda", "0.021 ail/20", *QS, v(0.021), p("aero/f16/dail")),
       fn("aero/coefficient/CYdr", "0.086 rdr/30", *QS, v(0.086), p("aero/f16/drdr")),
       damp("CYr", "r", None, "CYr"), damp("CYp", "p", None, "CYp"),
       "  </axis>",
       '  <axis name="Z">',
       fn("aero/coefficient/CZ0", "CZ0(alpha) (1 - (beta/57.3)^2)", *QS,
          jsb_table("CZ0", A, alpha, [r[0] for r in cz0], indent="        "),
          "<difference>" + v(1) + "<pow><quotient>" + p(BD) + v(57.3) + "</quotient>" + v(2) + "</pow></difference>"),
       fn("aero/coefficient/CZde", "-0.19 el/25", *QS, v(-0.19), "<quotient>" + p("fcs/elevator-pos-deg") + v(25) + "</quotient>"),
       damp("CZq", "q", None, "CZq"),
       "  </axis>",
       '  <axis name="ROLL">',
       fn("aero/coefficient/Cl0", "sgn(beta) CL0(alpha, |beta|)", *QS, p("metrics/bw-ft"), "<sign>" + p("aero/beta-rad") + "</sign>",
          jsb_table("CL0", A, alpha, cl0, MB, absbeta, indent="        ")),
       fn("aero/coefficient/Clda", "DLDA(alpha, beta) ail/20", *QS, p("metrics/bw-ft"), p("aero/f16/dail"),
          jsb_table("DLDA", A, alpha, dlda, BD, beta, indent="        ")),
       fn("aero/coefficient/Cldr", "DLDR(alpha, beta) rdr/30", *QS, p("metrics/bw-ft"), p("aero/f16/drdr"),
          jsb_table("DLDR", A, alpha, dldr, BD, beta, indent="        ")),
       damp("Clr", "r", "metrics/bw-ft", "Clr"), damp("Clp", "p", "metrics/bw-ft", "Clp"),
       "  </axis>",
       '  <axis name="PITCH">',
       fn("aero/coefficient/Cm0", "CM0(alpha, el)", *QS, p("metrics/cbarw-ft"),
          jsb_table("CM0", A, alpha, cm0, "fcs/elevator-pos-deg", de, indent="        ")),
       damp("Cmq", "q", "metrics/cbarw-ft", "Cmq"),
       "  </axis>",
       '  <axis name="YAW">',
       fn("aero/coefficient/Cn0", "sgn(beta) CN0(alpha, |beta|)", *QS, p("metrics/bw-ft"), "<sign>" + p("aero/beta-rad") + "</sign>",
          jsb_table("CN0", A, alpha, cn0, MB, absbeta, indent="        ")),
       fn("aero/coefficient/Cnda", "DNDA(alpha, beta) ail/20", *QS, p("metrics/bw-ft"), p("aero/f16/dail"),
          jsb_table("DNDA", A, alpha, dnda, BD, beta, indent="        ")),
       fn("aero/coefficient/Cndr", "DNDR(alpha, beta) rdr/30", *QS, p("metrics/bw-ft"), p("aero/f16/drdr"),
          jsb_table("DNDR", A, alpha, dndr, BD, beta, indent="        ")),
       damp("Cnr", "r", "metrics/bw-ft", "Cnr"), damp("Cnp", "p", "metrics/bw-ft", "Cnp"),
       "  </axis>",
       "</aerodynamics>", ""]

main = f'''<?xml version="1.0"?>
<!-- NASA F-16 low-fidelity model (Nguyen et al. 1979, NASA TP-1538; Stevens & Lewis) as a
     JSBSim aircraft file; written by scripts/make_f16_import_models.py. See README.md. -->
<fdm_config name="f16_jsbsim" version="2.0" release="BETA">
  <fileheader>
    <author>Spinscape (re-expression of resources/models/f16)</author>
    <description>NASA F-16 low-fidelity aerodynamics, 20,500 lbf at g = 32.17 ft/s^2</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2">{fmt(S)}</wingarea>
    <wingspan unit="FT">{fmt(B)}</wingspan>
    <chord unit="FT">{fmt(CBAR)}</chord>
    <!-- moment reference xcgr = 0.35 cbar aft of the leading edge (structural x aft) -->
    <location name="AERORP" unit="IN"><x>{RP_IN!r}</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">9496</ixx>
    <iyy unit="SLUG*FT2">55814</iyy>
    <izz unit="SLUG*FT2">63100</izz>
    <!-- JSBSim's ixz is minus the product of inertia: Jxz = 982 slug ft^2 -->
    <ixz unit="SLUG*FT2">-982</ixz>
    <!-- pound-mass giving the built-in's 20,500 lbf / 32.17 ft/s^2 = 637.24 slug -->
    <emptywt unit="LBS">{MASS_KG / LB!r}</emptywt>
    <location name="CG" unit="IN"><x>{RP_IN!r}</x><y>0</y><z>0</z></location>
  </mass_balance>
  <propulsion>
    <!-- thrust along body x through the c.g., as Stevens & Lewis -->
    <engine file="f16_f100">
      <thruster file="direct">
        <location unit="IN"><x>{RP_IN!r}</x><y>0</y><z>0</z></location>
        <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
      </thruster>
    </engine>
  </propulsion>
  <flight_control name="none"/>
  <aerodynamics file="f16_aerodynamics.xml"/>
</fdm_config>
'''

# ---------------------------------------------------------------- DAVE-ML
def dml_bp(bpid, vals, units):
    return (f'  <breakpointDef bpID="{bpid}" units="{units}">\n    <bpVals>' + ", ".join(fmt(x) for x in vals)
            + "</bpVals>\n  </breakpointDef>")


def dml_table_fn(name, out, ins, bps, values):
    flat = [x for r in values for x in (r if isinstance(r, list) else [r])]
    refs = "".join(f'<bpRef bpID="{b}"/>' for b in bps)
    ivs = "\n".join(f'    <independentVarRef varID="{i}" extrapolate="neither" interpolate="linear"/>' for i in ins)
    return (f'  <function name="{name}">\n{ivs}\n    <dependentVarRef varID="{out}"/>\n    <functionDefn>\n'
            f'      <griddedTableDef gtID="{name}_table">\n        <breakpointRefs>{refs}</breakpointRefs>\n'
            f"        <dataTable>" + ", ".join(fmt(x) for x in flat) + "</dataTable>\n      </griddedTableDef>\n"
            "    </functionDefn>\n  </function>")


def var(vid, units, desc, init=None, calc=None):
    iv = f' initialValue="{fmt(init)}"' if init is not None else ""
    body = f"<description>{desc}</description>"
    if calc:
        body += f"<calculation><math>{calc}</math></calculation>"
    return f'  <variableDef name="{vid}" varID="{vid}" units="{units}"{iv}>{body}</variableDef>'


def ap(op, *a):
    return f"<apply><{op}/>" + "".join(a) + "</apply>"


def ci(x):
    return f"<ci>{x}</ci>"


def cn(x):
    return f"<cn>{fmt(x)}</cn>"


dml = ['<?xml version="1.0" encoding="UTF-8"?>',
       "<!-- NASA F-16 low-fidelity aerodynamics (TP-1538 / Stevens & Lewis) in DAVE-ML (AIAA S-119);",
       "     written by scripts/make_f16_import_models.py from resources/models/f16. -->",
       "<DAVEfunc>",
       '  <fileHeader name="F-16 low-fidelity aerodynamics"><author name="Spinscape"/>'
       "<description>Re-expression of the built-in NASA F-16 for the import cross-check</description></fileHeader>"]
for vid, units, desc in [("VT", "ft_s", "true airspeed"), ("ALPHA", "deg", "angle of attack"),
                         ("BETA", "deg", "sideslip"), ("PB", "rad_s", "roll rate"), ("QB", "rad_s", "pitch rate"),
                         ("RB", "rad_s", "yaw rate"), ("EL", "deg", "elevator, TE down +"),
                         ("AIL", "deg", "aileron (+ gives negative roll)"), ("RDR", "deg", "rudder (+ gives negative yaw)")]:
    dml.append(var(vid, units, desc, 0))
dml += [var("XCG", "nd", "c.g. in fractions of cbar", 0.35), var("XCGR", "nd", "moment reference", XCGR),
        var("CBAR", "ft", "mean chord", CBAR), var("BSPAN", "ft", "span", B)]
for n in ["CX0", "CM0", "CZ0", "CL0", "CN0", "DLDA", "DLDR", "DNDA", "DNDR"] + damping_names:
    dml.append(var(n, "nd", n + " table"))
dml += [var("ABSBETA", "deg", "|beta|", calc=ap("abs", ci("BETA"))),
        var("SGNBETA", "nd", "sign(beta), 1 at 0 (the |beta| = 0 column is zero)",
            calc="<piecewise><piece>" + cn(-1) + ap("lt", ci("BETA"), cn(0)) + "</piece><otherwise>" + cn(1)
                 + "</otherwise></piecewise>"),
        var("CQ", "nd", "cbar q / 2V", calc=ap("divide", ap("times", ci("CBAR"), ci("QB")), ap("times", cn(2), ci("VT")))),
        var("B2V", "s", "b / 2V", calc=ap("divide", ci("BSPAN"), ap("times", cn(2), ci("VT")))),
        var("DAIL", "nd", "ail/20", calc=ap("divide", ci("AIL"), cn(20))),
        var("DRDR", "nd", "rdr/30", calc=ap("divide", ci("RDR"), cn(30))),
        var("CX", "nd", "body x force coefficient", calc=ap("plus", ci("CX0"), ap("times", ci("CQ"), ci("CXq")))),
        var("CY", "nd", "body y force coefficient",
            calc=ap("plus", ap("times", cn(-0.02), ci("BETA")), ap("times", cn(0.021), ci("DAIL")),
                    ap("times", cn(0.086), ci("DRDR")),
                    ap("times", ci("B2V"), ap("plus", ap("times", ci("CYr"), ci("RB")), ap("times", ci("CYp"), ci("PB")))))),
        var("CZ", "nd", "body z force coefficient",
            calc=ap("plus", ap("times", ci("CZ0"), ap("minus", cn(1), ap("power", ap("divide", ci("BETA"), cn(57.3)), cn(2)))),
                    ap("times", cn(-0.19), ap("divide", ci("EL"), cn(25))), ap("times", ci("CQ"), ci("CZq")))),
        var("CL", "nd", "rolling moment coefficient",
            calc=ap("plus", ap("times", ci("SGNBETA"), ci("CL0")), ap("times", ci("DLDA"), ci("DAIL")),
                    ap("times", ci("DLDR"), ci("DRDR")),
                    ap("times", ci("B2V"), ap("plus", ap("times", ci("Clr"), ci("RB")), ap("times", ci("Clp"), ci("PB")))))),
        var("CM", "nd", "pitching moment coefficient about the c.g.",
            calc=ap("plus", ci("CM0"), ap("times", ci("CQ"), ci("Cmq")), ap("times", ci("CZ"), ap("minus", ci("XCGR"), ci("XCG"))))),
        var("CN", "nd", "yawing moment coefficient about the c.g.",
            calc=ap("minus", ap("plus", ap("times", ci("SGNBETA"), ci("CN0")), ap("times", ci("DNDA"), ci("DAIL")),
                                ap("times", ci("DNDR"), ci("DRDR")),
                                ap("times", ci("B2V"), ap("plus", ap("times", ci("Cnr"), ci("RB")), ap("times", ci("Cnp"), ci("PB"))))),
                    ap("times", ci("CY"), ap("minus", ci("XCGR"), ci("XCG")), ap("divide", ci("CBAR"), ci("BSPAN")))))]
dml += [dml_bp("ALPHA_bp", alpha, "deg"), dml_bp("EL_bp", de, "deg"), dml_bp("ABSBETA_bp", absbeta, "deg"),
        dml_bp("BETA_bp", beta, "deg")]
dml += [dml_table_fn("CX0_fn", "CX0", ["ALPHA", "EL"], ["ALPHA_bp", "EL_bp"], cx0),
        dml_table_fn("CM0_fn", "CM0", ["ALPHA", "EL"], ["ALPHA_bp", "EL_bp"], cm0),
        dml_table_fn("CZ0_fn", "CZ0", ["ALPHA"], ["ALPHA_bp"], [r[0] for r in cz0]),
        dml_table_fn("CL0_fn", "CL0", ["ALPHA", "ABSBETA"], ["ALPHA_bp", "ABSBETA_bp"], cl0),
        dml_table_fn("CN0_fn", "CN0", ["ALPHA", "ABSBETA"], ["ALPHA_bp", "ABSBETA_bp"], cn0)]
for n, t in [("DLDA", dlda), ("DLDR", dldr), ("DNDA", dnda), ("DNDR", dndr)]:
    dml.append(dml_table_fn(n + "_fn", n, ["ALPHA", "BETA"], ["ALPHA_bp", "BETA_bp"], t))
for n in damping_names:
    dml.append(dml_table_fn(n + "_fn", n, ["ALPHA"], ["ALPHA_bp"], DAMP[n]))
# NASA's 17 static check cases (checkcases_daveml_static.csv), run at every load.
dml.append("  <checkData>")
with open(os.path.join(SRC, "checkcases_daveml_static.csv")) as f:
    for row in csv.DictReader(f):
        ins = [("VT", "vt_fps", "ft_s"), ("ALPHA", "alpha_deg", "deg"), ("BETA", "beta_deg", "deg"),
               ("PB", "p_rps", "rad_s"), ("QB", "q_rps", "rad_s"), ("RB", "r_rps", "rad_s"),
               ("EL", "el_deg", "deg"), ("AIL", "ail_deg", "deg"), ("RDR", "rdr_deg", "deg"), ("XCG", "xcg_frac", "nd")]
        outs = [("CX", "CX"), ("CY", "CY"), ("CZ", "CZ"), ("CL", "Cl"), ("CM", "Cm"), ("CN", "Cn")]
        sig = lambda vid, val, u, tol=None: (f"<signal><varID>{vid}</varID><signalUnits>{u}</signalUnits>"
                                             f"<signalValue>{val}</signalValue>" + (f"<tol>{tol}</tol>" if tol else "") + "</signal>")
        dml.append(f'    <staticShot name="{row["name"]}">')
        dml.append("      <checkInputs>" + "".join(sig(v_, row[k], u) for v_, k, u in ins) + "</checkInputs>")
        dml.append("      <checkOutputs>" + "".join(sig(v_, row[k], "nd", row["tol"]) for v_, k in outs) + "</checkOutputs>")
        dml.append("    </staticShot>")
dml += ["  </checkData>", "</DAVEfunc>", ""]

for d in ("f16_jsbsim", "f16_daveml"):
    os.makedirs(os.path.join(ROOT, "resources", "models", d), exist_ok=True)
with open(os.path.join(ROOT, "resources/models/f16_jsbsim/f16_aerodynamics.xml"), "w") as f:
    f.write("\n".join(jsb))
with open(os.path.join(ROOT, "resources/models/f16_jsbsim/f16_jsbsim.xml"), "w") as f:
    f.write(main)
with open(os.path.join(ROOT, "resources/models/f16_daveml/f16_aero.dml"), "w") as f:
    f.write("\n".join(dml))
print("wrote resources/models/f16_jsbsim/ and resources/models/f16_daveml/f16_aero.dml")

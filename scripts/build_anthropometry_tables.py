"""Writes the shipped anthropometric tables (python/manikin/data/anthropometry/*.csv) from the reference
files in tests/data/anthropometry/. Kept for provenance: the shipped CSVs are the source of truth; run
this only to regenerate them after a deliberate change, and review the diff.

Fixes applied (each is also noted inside the CSV it affects):
- dempster_winter: Winter prints the head-and-neck radius of gyration about the proximal end as 0.116; the
  parallel-axis theorem gives 1.116. Only the radius about the COM is shipped, so the fix is recorded, not
  needed; the end radii are checked against the parallel-axis theorem by scripts/ and tests.
- dendamrongvit2002 foot: Table 4.3's "Ankle-Ball" (0.189360814) is a copy of the torso COM value; it is
  not used here (the foot row uses the heel-to-toe length and the heel-to-COM distance of Table 4.1).
"""

import csv
import io
import math
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
SHARED = HERE.parent / "tests" / "data" / "anthropometry"  # copies with provenance (tests/data/README.md)
OUT = HERE.parent / "python" / "manikin" / "data" / "anthropometry"
G = 9.81  # m/s^2, the value of the thesis's Lingo listing (m = W / 9.81)

# The shipped format's columns: one definition, the package's (run this with manikin installed).
from manikin.anthropometry import COLUMNS  # noqa: E402


def fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, int):
        return str(x)
    return repr(float(f"{x:.15g}"))


def write(name, header_lines, rows):
    buf = io.StringIO()
    for line in header_lines:
        buf.write(f"# {line}\n")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        w.writerow([fmt(r.get(c)) if c not in ("segment", "endpoints") else r.get(c, "") for c in COLUMNS])
    (OUT / f"{name}.csv").write_text(buf.getvalue())


def read_tsv(path):
    lines = [ln.rstrip("\n") for ln in open(path) if ln.strip()]
    return [ln.split("\t") for ln in lines]


def deleva(sex):
    # de Leva (1996) Table 4: mean segment lengths (mm) of the reference subjects, main rows only.
    lengths = {
        "male": {
            "Head": 203.3,
            "Trunk": 531.9,
            "Upper trunk": 170.7,
            "Middle trunk": 215.5,
            "Lower trunk": 145.7,
            "Upper arm": 281.7,
            "Forearm": 268.9,
            "Hand": 86.2,
            "Thigh": 422.2,
            "Shank": 434.0,
            "Foot": 258.1,
        },
        "female": {
            "Head": 200.2,
            "Trunk": 529.3,
            "Upper trunk": 142.5,
            "Middle trunk": 205.3,
            "Lower trunk": 181.5,
            "Upper arm": 275.1,
            "Forearm": 264.3,
            "Hand": 78.0,
            "Thigh": 368.5,
            "Shank": 432.3,
            "Foot": 228.3,
        },
    }[sex]
    count = {
        "Head": 1,
        "Trunk": 1,
        "Upper arm": 2,
        "Forearm": 2,
        "Hand": 2,
        "Thigh": 2,
        "Shank": 2,
        "Foot": 2,
    }
    rows = []
    for seg, ends, mass, com, _rg_sag, rg_trans, _rg_long in read_tsv(SHARED / f"BSP{sex}_ZdeLeva.txt")[1:]:
        seg = seg.strip()
        rows.append(
            {
                "segment": seg.lower().replace(" ", "_"),
                "endpoints": ends.strip(),
                "count": count.get(seg, 0),
                "mass_fraction": float(mass),
                "com": float(com),
                # sagittal-plane rotation is about the medio-lateral (transverse) axis
                "gyration": float(rg_trans),
                "length_m": lengths[seg] / 1000.0 if seg in lengths else None,
            }
        )
    ref = {"male": ("73.0", "1.741"), "female": ("61.9", "1.735")}[sex]
    write(
        f"deleva_{sex}",
        [
            f"name: deleva_{sex}",
            "source: de Leva P. (1996) Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters. "
            "J Biomech 29(9):1223-1230, Table 4 (" + sex + "); lengths are the Table 4 mean segment lengths.",
            "source: values via BMClab/BMC data/BSP" + sex + "_ZdeLeva.txt (CC BY 4.0).",
            f"reference_mass_kg: {ref[0]}",
            f"reference_stature_m: {ref[1]}",
            "note: com is a fraction of length from the first endpoint (the foot from HEEL, the head from VERT).",
            "note: gyration is de Leva's radius about the transverse (medio-lateral) axis, the axis of "
            "sagittal-plane rotation.",
            "note: count 0 marks the alternative and subdivided rows; the count > 0 rows partition the body.",
            "note: rows without length_m (alternative endpoints) cannot be scaled by stature; pass lengths.",
        ],
        rows,
    )


def dempster_winter():
    # Drillis & Contini (1966) segment-length/stature ratios as drawn in Winter (2009) Fig. 4.1.
    ratio = {
        "Hand": 0.108,
        "Forearm": 0.146,
        "Upper arm": 0.186,
        "Forearm hand": 0.146,
        "Total arm": 0.332,
        "Leg": 0.246,
        "Thigh": 0.245,
        "Foot leg": 0.246,
        "Total leg": 0.491,
        "Trunk": 0.288,
        "Trunk head neck": 0.288,
        "HAT": 0.288,
    }
    count = {
        "Hand": 2,
        "Forearm": 2,
        "Upper arm": 2,
        "Foot": 2,
        "Leg": 2,
        "Thigh": 2,
        "Head neck": 1,
        "Thorax": 1,
        "Abdomen": 1,
        "Pelvis": 1,
    }
    rows = []
    for seg, ends, mass, cm_prox, _cm_dist, rg_cm, _rg_prox, _rg_dist in read_tsv(
        SHARED / "BSP_DempsterWinter.txt"
    )[1:]:
        rg = float(rg_cm)
        rows.append(
            {
                "segment": seg.strip().lower().replace(" ", "_"),
                # BMClab's file prints the abdomen's endpoints as T12L1-GTR; its landmark list (and Dempster)
                # give T12-L1 / L4-L5.
                "endpoints": "T12L1-L4L5" if seg.strip() == "Abdomen" else ends.strip(),
                "count": count.get(seg.strip(), 0),
                "mass_fraction": float(mass),
                "com": float(cm_prox),
                "gyration": None if math.isnan(rg) else rg,
                "length_to_stature": ratio.get(seg.strip()),
            }
        )
    write(
        "dempster_winter",
        [
            "name: dempster_winter",
            "source: Winter D.A. (2009) Biomechanics and Motor Control of Human Movement, 4th ed., Table 4.1 "
            "(after Dempster 1955); values via BMClab/BMC data/BSP_DempsterWinter.txt (CC BY 4.0).",
            "source: length_to_stature from Drillis R. & Contini R. (1966), as drawn in Winter (2009) Fig. 4.1: "
            "hand 0.108, forearm 0.146, upper arm 0.186, thigh 0.245 (0.530-0.285), leg 0.246 (0.285-0.039), "
            "trunk GTR-SJC 0.288 (0.818-0.530), total arm 0.332, total leg 0.491.",
            "note: no reference subject (Dempster's are cadavers): pass mass and stature, or measured lengths.",
            "note: foot (LMAL-MT2), head-neck, thorax, abdomen and pelvis have no published length ratio for "
            "these endpoints: pass measured lengths for them.",
            "note: misprint fixed in the source table: head-neck radius of gyration about the proximal end is "
            "printed 0.116; the parallel-axis theorem gives 1.116 (only the radius about the COM is shipped).",
            "note: abdomen endpoints: BMClab's file prints T12L1-GTR; Dempster's landmarks (and BMClab's own "
            "landmark list) give T12-L1 to L4-L5, shipped here.",
            "note: the book's total-leg end radii (0.560, 0.650) do not satisfy the parallel-axis theorem with "
            "its COM radius 0.326; the COM radius is shipped as printed.",
        ],
        rows,
    )


def thesis():
    t = {r["segment"]: r for r in csv.DictReader(open(SHARED / "thesis_anthropometry.csv"))}
    foot = {
        r["quantity"]: float(r["value_m"])
        for r in csv.DictReader(open(SHARED / "thesis_foot_anthropometry.csv"))
    }
    count = {
        "hand": 2,
        "forearm": 2,
        "upper_arm": 2,
        "neck_head": 1,
        "torso": 1,
        "thigh": 2,
        "shank": 2,
        "foot": 2,
    }
    total_weight = sum(count[s] * float(t[s]["weight_N"]) for s in count)
    rows = []
    for s in ["hand", "forearm", "upper_arm", "neck_head", "torso", "thigh", "shank"]:
        L = float(t[s]["length_m"])
        rows.append(
            {
                "segment": s,
                "count": count[s],
                "mass_fraction": float(t[s]["weight_N"]) / total_weight,
                "com": float(t[s]["com_from_proximal_m"]) / L,
                "length_m": L,
            }
        )
    foot_length = foot["foot_length_total_x"]
    rows.append(
        {
            "segment": "foot",
            "endpoints": "HEEL-TTIP",
            "count": 2,
            "mass_fraction": float(t["foot"]["weight_N"]) / total_weight,
            "com": float(t["foot_heel"]["com_from_proximal_m"]) / foot_length,
            "length_m": foot_length,
        }
    )
    write(
        "dendamrongvit2002",
        [
            "name: dendamrongvit2002",
            "source: Dendamrongvit S. (2002) MSc thesis, Tables 4.1-4.2 (after Roebuck, Kroemer & Thomson 1975) "
            "and Table 4.3 (foot, after Pheasant 1986 and Kerk 1992).",
            f"reference_mass_kg: {total_weight / G!r}",
            "note: mass_fraction = segment weight / whole-body weight (Table 4.2, limbs counted twice); "
            f"reference mass = {total_weight!r} N / 9.81 m/s^2 (the listing's g).",
            "note: com = Table 4.1 COM distance / length, from the proximal end (hand from the wrist, upper arm "
            "from the shoulder, thigh from the hip, shank from the knee, neck-head from the neck). The Lingo "
            "listing measures the upper-arm COM 0.513 from the elbow instead.",
            "note: foot: length = Table 4.3 total foot length (heel to toe), com = heel-to-COM distance "
            "(Table 4.1 Foot_Heel COM, 0.1157 m = back length 0.0547 + ankle-COM 0.0610) / length = 0.44.",
            "note: no stature and no radii of gyration are given: scale by mass only, or pass lengths.",
            "note: Table 4.3's Ankle-Ball value (0.189360814) copies the torso COM; not used (foot geometry "
            "lives in dendamrongvit2002_foot.csv).",
        ],
        rows,
    )
    out = [
        "# name: dendamrongvit2002_foot",
        "# source: Dendamrongvit (2002) Table 4.3 (after Pheasant 1986 and Kerk 1992); metres; x forward from the",
        "# source: toe, y up from the floor, as in the thesis's Figure 4.1.",
        "# note: ankle_to_ball 0.189360814 is printed (a copy of the torso COM);",
        f"# note: the geometry gives hypot(foot_length_front_x - toe_to_ball, foot_height_y) = "
        f"{math.hypot(foot['foot_length_front_x'] - foot['toe_to_ball'], foot['foot_height_y'])!r}, shipped here.",
        "quantity,value_m",
    ]
    for k, v in foot.items():
        if k == "ankle_to_ball":
            v = math.hypot(foot["foot_length_front_x"] - foot["toe_to_ball"], foot["foot_height_y"])
        out.append(f"{k},{v!r}")
    (OUT / "dendamrongvit2002_foot.csv").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    deleva("male")
    deleva("female")
    dempster_winter()
    thesis()

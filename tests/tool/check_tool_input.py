#!/usr/bin/env python3
# naokick-tool's command-line checks (issue 19, defect 9): each bad input is refused with a
# message naming it and a non-zero exit, not answered (exit 0) or crashed on.
# Usage: check_tool_input.py NAOKICK_TOOL CONFIG_DIR
import subprocess, sys

tool, config = sys.argv[1], sys.argv[2]
# (arguments, expected exit code, a part of stderr)
CASES = [
    (["dms", "--pixel", "300,400", "--head", "60,25"], 1, "no DMS network serves the bottom camera at head yaw 60"),
    (["dms", "--pixel", "700,400"], 2, "--pixel: (700, 400) is outside the 640×480 image"),
    (["dms", "--pixel", "1e300,400"], 2, "is outside the 640×480 image"),
    (["dms", "--pixel", "-1,400"], 2, "is outside the 640×480 image"),
    (["dms", "--pixel", "300,400", "--head", "200,0"], 2, "--head: HeadYaw = 200° is beyond its limits"),
    (["experiment", "--seed", "-1", "--ball", "0.15,0.05", "--target", "1,0"], 2,
     "--seed: '-1' is not a whole number ≥ 0"),
    (["fk", "--joints", "0,0,0,3,0,0"], 2, "LKneePitch = 3 rad is beyond its limits"),
    # All zeros: the elbows cannot be straight (ElbowRoll ≤ −0.0349 rad).
    (["com", "--joints", ",".join(["0"] * 25)], 2, "LElbowRoll = 0 rad is beyond its limits"),
    (["render", "--out", "x.png", "--seed", "-1"], 2, "--seed: '-1' is not a whole number ≥ 0"),
    (["render", "--out", "x.png", "--noise", "nan"], 2, "--noise: 'nan' is not finite"),
    (["dms-train", "--network", "bottom", "--data", ".", "--iterations", "-3"], 2, "--iterations"),
    (["render", "--out", "x.png", "--seed", "-1"], 2, "--seed: '-1' is not a whole number ≥ 0"),
    (["render", "--out", "x.png", "--noise", "nan"], 2, "--noise: 'nan' is not finite"),
    (["dms-train", "--network", "bottom", "--data", ".", "--learning-rate", "nan"], 2,
     "--learning-rate: 'nan' is not finite"),
    (["dms-eval", "--network", "bottom", "--data", ".", "--calibration-images", "-1"], 2,
     "--calibration-images"),
]
# Still answered: a good pixel, angles within the limits, and beyond them when asked for.
GOOD = [
    ["dms", "--pixel", "300,400"],
    ["fk", "--joints", "0,0,0,1,0,0"],
    ["fk", "--joints", "0,0,0,3,0,0", "--allow-beyond-limits"],
]

failures = 0
for args, code, message in CASES:
    r = subprocess.run([tool, *args, "--config", config], capture_output=True, text=True)
    if r.returncode != code or message not in r.stderr:
        failures += 1
        print(f"FAIL {' '.join(args)}: exit {r.returncode} (want {code}), stderr: {r.stderr!r}")
for args in GOOD:
    r = subprocess.run([tool, *args, "--config", config], capture_output=True, text=True)
    if r.returncode != 0:
        failures += 1
        print(f"FAIL {' '.join(args)}: exit {r.returncode}, stderr: {r.stderr!r}")
print(f"{len(CASES) + len(GOOD) - failures} of {len(CASES) + len(GOOD)} cases as expected")
sys.exit(1 if failures else 0)

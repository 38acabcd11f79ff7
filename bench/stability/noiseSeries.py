"""Pressure noise of a stability run at every written state, not only the last one.

usage: etc/python bench/stability/noiseSeries.py CASE [CASE ...]

CASE is a case folder of bench/stability/run.sh (it holds case.info with dx and pref). The noise
of one state is analyse.py's: RMS of p minus its kernel-weighted linear least-squares fit over
the fluid neighbours, over p_ref. Prints mean, median and last over the written states after t = 0,
and the series.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analyse  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for case in sys.argv[1:]:
        info = analyse.read_info(case, "case.info")
        if "dx" not in info or "pref" not in info:
            sys.exit("noiseSeries: %s/case.info has no dx or pref" % case)
        dx, pref = float(info["dx"]), float(info["pref"])
        times = sorted((float(n), n) for n in os.listdir(case)
                       if n.replace(".", "", 1).isdigit() and float(n) > 0)
        noise = [analyse.field_measures(os.path.join(case, n), dx, pref)[0] for _, n in times]
        if not noise:
            print("%s: no written state after t = 0" % case)
            continue
        print("%s: mean %.2f median %.2f last %.2f over %d states [%s]"
              % (case, np.mean(noise), np.median(noise), noise[-1], len(noise), " ".join("%.1f" % v for v in noise)))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The on-line equilibrium (3.74b)-(3.75) of the thesis's double-integrator loop (3.64), per gain set:
where it is and why it is a saddle in nD (docs/THESIS_NOTES.md, chapter 3's errata). Standard library only.

    scripts/ch3_saddle.py [k1 k2 k3 k4 k5 d_r]...   (groups of six numbers; default: the sets below)

For each set: d_12 (the root of (3.74b) in (0, d_r)), rho~_i = a_i rho_12,r (3.75), the eigenvalues of
the potential's Hessian along the line (both > 0: a minimum, so stable in 1D) and across it (one < 0),
and the unstable eigenvalue of (3.64) that each transverse axis adds in nD: the positive root of
det(l^2 I + l diag(k2, k4) + H_perp) = 0. tests/agent/test_point_law.cpp asserts the same facts on the
law's own right-hand side. Exit codes: 0 done, 3 bad command line.
"""

import math
import sys

DEFAULT = [
    (3, 1, 3, 1, 0.5, 1),  # §4.3: k1 = 3 k2 = k3 = 3 k4 = 3, k5 = 0.5, d_12,r = 1 m
    (3, 1, 3, 1, 1.0, 1),  # the same with k5 = 1 (§4.2)
    (3, 1, 2, 1.5, 0.5, 1),  # unequal agents
    (2, 1, 1, 1, 1, 2),  # §3.2.1's k1 = 2 k2 = 2 k3 = 2 k4 = 2 and d_12,r = 2 m put into (3.63), k5 = 1
]


def bisect(f, lo, hi):
    assert f(lo) < 0 < f(hi)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def sym2_eig(a, b, c):  # eigenvalues of [[a, b], [b, c]], ascending
    m, r = 0.5 * (a + c), math.hypot(0.5 * (a - c), b)
    return m - r, m + r


def analyse(k1, k2, k3, k4, k5, dr):
    d = bisect(lambda s: k1 * k3 * dr * s**4 + k1 * k3 * dr**2 * s**3 + (k1 + k3) * k5 * (s - dr), 0.0, dr)
    D = k1 * k3 * dr * d**4 - (k1 + k3) * k5 * (dr - d)
    a1, a2 = k3 * k5 * (dr - d) / D, k1 * k5 * (d - dr) / D  # (3.75)
    c = (dr - d) / (dr * d**4)
    phi2 = k5 * (1 / d**4 + 2 * (dr - d) / (dr * d**4))  # phi''(d), phi = k5/2 (1/d - 1/d_r)^2
    along = sym2_eig(k1 + phi2, -phi2, k3 + phi2)
    h11, h12, h22 = k1 - k5 * c, k5 * c, k3 - k5 * c
    across = sym2_eig(h11, h12, h22)
    l_plus = bisect(lambda l: (l * l + k2 * l + h11) * (l * l + k4 * l + h22) - h12 * h12, 0.0, 100.0)
    return d, a1, a2, along, across, l_plus


def main(argv):
    try:
        nums = [float(a) for a in argv]
    except ValueError as e:
        print(f"ch3_saddle.py: {e}", file=sys.stderr)
        return 3
    if len(nums) % 6 or any(x <= 0 for x in nums):
        print("ch3_saddle.py: give groups of six positive numbers k1 k2 k3 k4 k5 d_r", file=sys.stderr)
        return 3
    sets = [tuple(nums[i:i + 6]) for i in range(0, len(nums), 6)] or DEFAULT
    print("k1 k2 k3 k4 k5 d_r | d_12 | a_1 a_2 | Hessian along | Hessian across | unstable eigenvalue (nD)")
    for s in sets:
        d, a1, a2, along, across, l_plus = analyse(*s)
        print(f"{' '.join(f'{x:g}' for x in s)} | {d:.6f} | {a1:.6f} {a2:.6f} | "
              f"{along[0]:.4f} {along[1]:.4f} | {across[0]:.4f} {across[1]:.4f} | {l_plus:+.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

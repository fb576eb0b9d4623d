"""The IDM uniform-flow speed of the ring, shared by the results scripts that express ring
speeds as its percentage (results/speedometer/fresh_table.py, results/ring_seeds/table.py)."""


def uniform_flow(length_m, v0=30.0, headway_s=1.0, min_gap_m=2.0):
    """The IDM uniform-flow speed of 22 evenly spaced 5 m vehicles on the ring (its network
    length is L + 0.4 m of junction lanes; docs/dynamics.md: 4.834 m/s at L = 260), by
    bisection on the equilibrium gap."""
    gap = (length_m + 0.4 - 22 * 5.0) / 22
    lo, hi = 0.0, v0 * (1 - 1e-12)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (min_gap_m + mid * headway_s) / (1 - (mid / v0) ** 4) ** 0.5 < gap:
            lo = mid
        else:
            hi = mid
    return lo

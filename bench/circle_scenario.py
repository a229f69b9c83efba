#!/usr/bin/python3
"""Writes an N-drone antipodal-swap scenario (like scenarios/thesis/swap8-kavoid.yaml, radius grown
with N so neighbours start about 0.5 m apart) to stdout: circle_scenario.py N DURATION [K_AVOID]."""
import math
import sys

if len(sys.argv) < 3:
    sys.exit("usage: circle_scenario.py N DURATION [K_AVOID]")
n, duration = int(sys.argv[1]), float(sys.argv[2])
k_avoid = float(sys.argv[3]) if len(sys.argv) > 3 else 0.3
r = max(1.0, 0.25 * n / math.pi + 0.5)
print(f"name: circle{n}\nduration: {duration}\nformation: {{rho_f: [0, 0, -1.5]}}")
print(f"defaults:\n  gains: {{kp: 3, kv: 1, k_avoid: {k_avoid}}}\ndrones:")
for i in range(n):
    a = 2 * math.pi * i / n
    print(f"  - id: {i + 1}\n    reference: [{-r * math.cos(a):.6f}, {-r * math.sin(a):.6f}, 0]")
    print(f"    start: {{position: [{r * math.cos(a):.6f}, {r * math.sin(a):.6f}, 0]}}")

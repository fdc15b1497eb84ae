#!/usr/bin/env python3
"""Test vectors shared by the Rust and TypeScript tests, computed independently of anim-core:
plain Python floats and the formulas written out here from first principles (Hamilton products,
products of axis rotations, slerp from arccos), never from the project's code.

Run `python3 tests/vectors/generate.py > tests/vectors/vectors.json` to regenerate (deterministic)."""
import json
import math
import random

S = math.sqrt(2) / 2


def qmul(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return [a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0]


def axis_angle(axis, angle):
    s = math.sin(angle / 2)
    return [math.cos(angle / 2)] + [s * c for c in axis]


def ypr_quat(y, p, r):
    return qmul(qmul(axis_angle([0, 1, 0], y), axis_angle([1, 0, 0], p)), axis_angle([0, 0, 1], r))


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def flat(m):
    return [m[i][j] for i in range(3) for j in range(3)]


def det(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def slerp_long(a, b, t):
    dot = sum(x * y for x, y in zip(a, b))
    phi = math.acos(max(-1.0, min(1.0, dot)))
    s = math.sin(phi)
    return [math.sin((1 - t) * phi) / s * x + math.sin(t * phi) / s * y for x, y in zip(a, b)]


def random_unit(rng):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in v))
        if 0.1 < n <= 1:
            return [c / n for c in v]


def main():
    rng = random.Random(20261213)
    qa, qb, qg = [S, 0, S, 0], [S, 0, 0, S], [2, 0, 0, 0]
    named = {"qa": qa, "qb": qb, "qg": qg}
    conj = lambda q: [q[0], -q[1], -q[2], -q[3]]
    norm = lambda q: math.sqrt(sum(c * c for c in q))
    inv = lambda q: [c / norm(q) ** 2 for c in conj(q)]
    exercises = []
    for op, a, b, f in [
        ("add", "qa", "qb", lambda x, y: [i + j for i, j in zip(x, y)]),
        ("sub", "qa", "qb", lambda x, y: [i - j for i, j in zip(x, y)]),
        ("add", "qa", "qg", lambda x, y: [i + j for i, j in zip(x, y)]),
        ("sub", "qa", "qg", lambda x, y: [i - j for i, j in zip(x, y)]),
        ("mul", "qa", "qb", qmul), ("mul", "qb", "qa", qmul),
        ("mul", "qa", "qg", qmul), ("mul", "qg", "qa", qmul),
    ]:
        exercises.append({"op": op, "a": a, "b": b, "expected": f(named[a], named[b])})
    for name in ["qa", "qb", "qg"]:
        exercises.append({"op": "conj", "a": name, "expected": conj(named[name])})
        exercises.append({"op": "norm", "a": name, "expected": norm(named[name])})
        exercises.append({"op": "inv", "a": name, "expected": inv(named[name])})

    ry, rz = rot_y(math.pi / 2), rot_z(math.pi / 2)
    avg = [[(ry[i][j] + rz[i][j]) / 2 for j in range(3)] for i in range(3)]

    d = math.pi / 180
    ypr = []
    for _ in range(1000):
        y, p, r = rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi / 2, math.pi / 2), rng.uniform(-math.pi, math.pi)
        ypr.append({"ypr": [y, p, r], "quat": ypr_quat(y, p, r), "mat": flat(matmul(matmul(rot_y(y), rot_x(p)), rot_z(r)))})
    slerps = []
    for _ in range(1000):
        a, b, t = random_unit(rng), random_unit(rng), rng.uniform(0, 1)
        if abs(sum(x * y for x, y in zip(a, b))) > 0.999:
            continue
        slerps.append({"a": a, "b": b, "t": t, "slide_formula": slerp_long(a, b, t)})
    out = {
        "about": "Computed by tests/vectors/generate.py in plain Python, independently of anim-core.",
        "named": named,
        "slide15_exercises": exercises,
        "slide9": {"ry": flat(ry), "rz": flat(rz), "average": flat(avg), "determinant": det(avg),
                   "column_lengths": [math.sqrt(sum(avg[i][j] ** 2 for i in range(3))) for j in range(3)]},
        "slide18": {"slerp_third": slerp_long([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3), "lerp_third": [2 / 3, 1 / 3, 0, 0]},
        "slide12_gimbal": {
            "end": ypr_quat(90 * d, -90 * d, -90 * d),
            "euler_mid": ypr_quat(45 * d, -45 * d, -45 * d),
            "slerp_mid": slerp_long([1, 0, 0, 0], ypr_quat(90 * d, -90 * d, -90 * d), 0.5),
        },
        "ypr": ypr,
        "slerp": slerps,
    }
    print(json.dumps(out, indent=1))


main()

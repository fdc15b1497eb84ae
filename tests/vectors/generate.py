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


# Ken Perlin's improved noise (SIGGRAPH 2002), transcribed from his Java reference implementation
# (ImprovedNoise.java), with his permutation table; fBm as anim-core documents it (octave i sampled at
# lacunarity^i * p + i * (19.19, 7.31, 3.73), the sum divided by the sum of the amplitudes).
PERLIN_TABLE = [
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37,
    240, 21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177,
    33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166, 77, 146,
    158, 231, 83, 111, 229, 122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25,
    63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100,
    109, 198, 173, 186, 3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206,
    59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70, 221, 153,
    101, 155, 167, 43, 172, 9, 129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104, 218,
    246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107,
    49, 192, 214, 31, 181, 199, 106, 157, 184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205,
    93, 222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180,
]
PERM = PERLIN_TABLE + PERLIN_TABLE


def perlin_fade(t):
    return t * t * t * (t * (t * 6 - 15) + 10)


def perlin_lerp(t, a, b):
    return a + t * (b - a)


def perlin_grad(hash_, x, y, z):
    h = hash_ & 15
    u = x if h < 8 else y
    v = y if h < 4 else (x if h == 12 or h == 14 else z)
    return (u if (h & 1) == 0 else -u) + (v if (h & 2) == 0 else -v)


def perlin_noise(x, y, z):
    p = PERM
    X, Y, Z = math.floor(x) & 255, math.floor(y) & 255, math.floor(z) & 255
    x, y, z = x - math.floor(x), y - math.floor(y), z - math.floor(z)
    u, v, w = perlin_fade(x), perlin_fade(y), perlin_fade(z)
    A = p[X] + Y
    AA, AB = p[A] + Z, p[A + 1] + Z
    B = p[X + 1] + Y
    BA, BB = p[B] + Z, p[B + 1] + Z
    g, L = perlin_grad, perlin_lerp
    return L(w, L(v, L(u, g(p[AA], x, y, z), g(p[BA], x - 1, y, z)),
                  L(u, g(p[AB], x, y - 1, z), g(p[BB], x - 1, y - 1, z))),
             L(v, L(u, g(p[AA + 1], x, y, z - 1), g(p[BA + 1], x - 1, y, z - 1)),
                  L(u, g(p[AB + 1], x, y - 1, z - 1), g(p[BB + 1], x - 1, y - 1, z - 1))))


def perlin_fbm(pt, octaves, lacunarity, gain):
    total, amplitude, frequency, amplitudes = 0.0, 1.0, 1.0, 0.0
    for i in range(octaves):
        total += amplitude * perlin_noise(*[c * frequency + i * s for c, s in zip(pt, (19.19, 7.31, 3.73))])
        amplitudes += amplitude
        amplitude *= gain
        frequency *= lacunarity
    return total / amplitudes


def perlin_vectors():
    rng = random.Random(20261222)
    samples = []
    for _ in range(200):
        pt = [rng.uniform(-300, 300), rng.uniform(-300, 300), rng.uniform(-300, 300)]
        samples.append({"p": pt, "noise": perlin_noise(*pt)})
    fbm = []
    for _ in range(100):
        pt = [rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50)]
        octaves, lacunarity, gain = rng.randint(1, 10), rng.uniform(1, 4), rng.uniform(0, 1)
        fbm.append({"p": pt, "octaves": octaves, "lacunarity": lacunarity, "gain": gain,
                    "fbm": perlin_fbm(pt, octaves, lacunarity, gain)})
    return {"samples": samples, "fbm": fbm}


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
        "perlin": perlin_vectors(),
    }
    print(json.dumps(out, indent=1))


main()

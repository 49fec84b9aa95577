#!/usr/bin/env python3
"""Writes a large valid input file for input_memory (issue 19): a scene file of box obstacles, an
OBJ or a binary STL of small triangles, of about BYTES bytes.

    make_big_input.py scene|obj|stl BYTES OUT
"""
import random
import struct
import sys


def scene(n, out):
    head = ('{"format": "pcaprm-scene/1", "name": "big", "robot": {"model": "tx90-sah", '
            '"base": {"position": [-0.3185, 0.4251, 0.0], "yaw_deg": 180}}, "obstacles": [\n')
    tail = ('],\n"query": {"init": {"controls": [0.256, 0.333, 0.969, 0.462, 0.467, 0.703, 0.708, '
            '0.5, 0.0, 0.5, 0.5]}, "goal": {"controls": [0.274, 0.591, 0.797, 0.487, 0.333, 0.668, '
            '0.4, 0.851, 0.743, 1.0, 0.5]}}}\n')
    rng = random.Random(1)
    size = len(head) + len(tail)
    first = True
    out.write(head)
    i = 0
    while size < n:
        line = ('%s{"name": "b%d", "shape": "box", "size": [0.01, 0.01, 0.01], "pose": '
                '{"position": [%.6f, %.6f, %.6f]}}\n' % ('' if first else ',', i,
                                                         40 + rng.random(), rng.random(),
                                                         rng.random()))
        out.write(line)
        size += len(line)
        first = False
        i += 1
    out.write(tail)


def obj(n, out):
    rng = random.Random(2)
    size, k = 0, 0
    while size < n:
        x, y, z = rng.random(), rng.random(), rng.random()
        text = ('v %.6f %.6f %.6f\nv %.6f %.6f %.6f\nv %.6f %.6f %.6f\nf %d %d %d\n'
                % (x, y, z, x + 0.01, y, z, x, y + 0.01, z, 3 * k + 1, 3 * k + 2, 3 * k + 3))
        out.write(text)
        size += len(text)
        k += 1


def stl(n, out):
    count = max(1, (n - 84) // 50)
    out.write(b' ' * 80 + struct.pack('<I', count))
    rng = random.Random(3)
    for _ in range(count):
        x, y, z = rng.random(), rng.random(), rng.random()
        out.write(struct.pack('<12fH', 0, 0, 1, x, y, z, x + 0.01, y, z, x, y + 0.01, z, 0))


def main():
    kind, n, path = sys.argv[1], int(float(sys.argv[2])), sys.argv[3]
    if kind == 'stl':
        with open(path, 'wb') as out:
            stl(n, out)
    else:
        with open(path, 'w') as out:
            {'scene': scene, 'obj': obj}[kind](n, out)


if __name__ == '__main__':
    main()

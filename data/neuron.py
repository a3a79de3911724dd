#!/usr/bin/env python3
"""Writes data/neuron.swc: a small made-up pyramidal neuron in the SWC
format of NeuroMorpho.Org (a three-point soma, an apical dendrite with
oblique branches and a tuft, basal dendrites, an axon with collaterals).

    python3 data/neuron.py > data/neuron.swc

It is drawn, not traced: each branch grows in steps from its parent's end,
turning a little at random (a fixed linear congruential generator), and
splits in two at its end until its order runs out. Only +, -, *, / and
sqrt are used, all correctly rounded in IEEE doubles, so the file is the
same on any machine (tests/test_swc.c checks that). Its radii are thicker
than a real neuron's so that it shows at 500 x 500 pixels.
"""

import math
import sys


class Random:
    """Knuth's MMIX linear congruential generator: numbers in [-1, 1)."""

    def __init__(self, seed):
        self.state = seed

    def next(self):
        self.state = (self.state * 6364136223846793005 + 1442695040888963407) % (1 << 64)
        return (self.state >> 11) / float(1 << 52) - 1.0


def normalise(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class Neuron:
    def __init__(self, seed):
        self.random = Random(seed)
        self.samples = []  # (n, type, x, y, z, radius, parent)

    def add(self, kind, p, radius, parent):
        # Rounded as written, so that a branch continues from what the file says.
        p = tuple(round(c, 2) for c in p)
        self.samples.append((len(self.samples) + 1, kind, p[0], p[1], p[2], round(radius, 2), parent))
        return len(self.samples), p

    def jitter(self, d, amount, pull):
        r = self.random
        v = (d[0] + amount * r.next() + pull[0], d[1] + amount * r.next() + pull[1], d[2] + amount * r.next() + pull[2])
        return normalise(v)

    def grow(self, kind, parent, start, d, steps, step, r0, r1, order, spread, pull=(0.0, 0.0, 0.0)):
        """A branch of `steps` samples from sample `parent` at `start`,
        its radius from r0 to r1, then two children while order > 0."""
        p = start
        for k in range(steps):
            d = self.jitter(d, 0.25, pull)
            p = (p[0] + step * d[0], p[1] + step * d[1], p[2] + step * d[2])
            parent, p = self.add(kind, p, r0 + (r1 - r0) * (k + 1) / steps, parent)
        if order == 0:
            return
        side = normalise(cross(d, self.jitter((0.3, 0.2, 1.0), 0.5, (0.0, 0.0, 0.0))))
        for sign in (1.0, -1.0):
            child = normalise((d[0] + sign * spread * side[0], d[1] + sign * spread * side[1], d[2] + sign * spread * side[2]))
            more = int(steps * 0.8) if steps > 5 else steps
            self.grow(kind, parent, p, child, more, step, r1, max(r1 * 0.75, 0.5), order - 1, spread, pull)


def neuron():
    n = Neuron(20240611)
    rs = 8.0
    soma, centre = n.add(1, (0.0, 0.0, 0.0), rs, -1)
    n.add(1, (0.0, -rs, 0.0), rs, soma)
    n.add(1, (0.0, rs, 0.0), rs, soma)
    # The apical dendrite: a trunk up the y axis with oblique branches on
    # the way, ending in a tuft.
    parent, p, d = soma, centre, (0.0, 1.0, 0.0)
    obliques = [((1.0, 0.2, 0.4), 10), ((-1.0, 0.3, -0.2), 9), ((0.6, 0.3, -1.0), 8), ((-0.7, 0.4, 1.0), 7)]
    for leg, (side, steps) in enumerate(obliques):
        for k in range(6):
            d = n.jitter(d, 0.12, (0.0, 0.25, 0.0))
            p = (p[0] + 4.0 * d[0], p[1] + 4.0 * d[1], p[2] + 4.0 * d[2])
            parent, p = n.add(4, p, 3.2 - 0.3 * leg - 0.05 * k, parent)
        n.grow(4, parent, p, normalise(side), steps, 4.0, 1.8, 1.3, 1, 0.8)
    for side in ((1.0, 0.8, 0.3), (-1.0, 0.8, -0.2), (0.1, 1.0, 1.0), (0.2, 1.0, -1.0)):
        n.grow(4, parent, p, normalise(side), 7, 4.0, 1.8, 1.3, 2, 0.8, (0.0, 0.1, 0.0))
    # Basal dendrites: five stems around and below the soma.
    for side in ((1.0, -0.3, 0.2), (-1.0, -0.3, 0.3), (0.3, -0.4, 1.0), (-0.2, -0.3, -1.0), (0.7, -1.0, -0.6)):
        n.grow(3, soma, centre, normalise(side), 8, 4.0, 2.2, 1.5, 2, 0.9)
    # The axon: down from the soma, with two collaterals.
    parent, p, d = soma, centre, (0.0, -1.0, 0.0)
    for collateral in ((1.0, -0.2, 0.3), (-1.0, -0.3, -0.4), None):
        for k in range(7):
            d = n.jitter(d, 0.1, (0.0, -0.3, 0.0))
            p = (p[0] + 4.0 * d[0], p[1] + 4.0 * d[1], p[2] + 4.0 * d[2])
            parent, p = n.add(2, p, 1.3, parent)
        if collateral:
            n.grow(2, parent, p, normalise(collateral), 10, 4.0, 1.1, 0.9, 1, 0.8, (0.0, -0.1, 0.0))
    return n.samples


def main():
    out = sys.stdout
    out.write("# A made-up pyramidal neuron, the SWC sample of 3Dgen (written by data/neuron.py).\n")
    out.write("# Soma: NeuroMorpho's three-point form; radii in micrometres, thicker than life.\n")
    out.write("# n type x y z radius parent\n")
    for s in neuron():
        out.write("%d %d %.2f %.2f %.2f %.2f %d\n" % s)


if __name__ == "__main__":
    main()

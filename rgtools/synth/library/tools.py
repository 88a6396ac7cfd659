"""Tool family: cutting, driving and hand tools, office and workshop items."""

from __future__ import annotations

import numpy as np
from manifold3d import CrossSection, Manifold

from rgtools.synth.library.primitives import (
    SEGMENTS,
    along_x,
    box,
    capsule,
    cyl,
    extrude,
    rod_x,
    rounded_box,
)


def _scissors(rng, tag):
    lb = rng.uniform(0.07, 0.1)
    # thick moulded finger loops (16.5 mm) that carry the closed blades at their top: lying on the table, a
    # gripper can close across a loop or pinch the blades' tip without its fingers reaching into the table
    ring = CrossSection.circle(0.0185, SEGMENTS) - CrossSection.circle(0.0125, SEGMENTS)
    handle = Manifold()
    for side in (-1.0, 1.0):
        handle += Manifold.extrude(ring, 0.0165).translate((-0.056, side * 0.02, 0))
        handle += box(0.03, 0.008, 0.0165, center=(-0.03, side * 0.01, 0.00825))
    handle += cyl(0.0165, 0.007).translate((-0.014, 0, 0))  # the pivot
    handle = tag(handle, "handle")
    blades = extrude([(-0.02, -0.002), (lb, -0.003), (lb, 0.004), (-0.02, 0.013)], 0.0025, 0.0115)
    blades += extrude([(-0.02, 0.002), (lb, 0.003), (lb, -0.004), (-0.02, -0.013)], 0.0025, 0.014)
    return handle + tag(blades, "blade")


def _screwdriver(rng, tag):
    lh, ls, rh = rng.uniform(0.08, 0.1), rng.uniform(0.08, 0.12), rng.uniform(0.012, 0.016)
    handle = tag(along_x(Manifold.cylinder(lh, rh, rh * 0.85, 10)).translate((-lh, 0, 0)), "handle")
    shaft = tag(along_x(cyl(ls + 0.005, 0.003)).translate((-0.005, 0, 0)), "shaft")
    return handle + shaft


def _power_drill(rng, tag):
    lb, rb = rng.uniform(0.15, 0.18), rng.uniform(0.027, 0.033)
    battery = tag(rounded_box(0.085, 0.07, 0.036, 0.006, center=(0, 0, 0.018)), "battery pack")
    zh = 0.034 + 0.11
    handle = tag(rounded_box(0.036, 0.032, 0.12, 0.008).rotate((0, -12.0, 0)).translate((0.004, 0, 0.09)),
                 "handle")
    body = tag(along_x(cyl(lb, rb)).translate((-0.06, 0, zh + rb - 0.01)), "body")
    chuck = tag(along_x(cyl(0.045, 0.018, 0.011)).translate((lb - 0.062, 0, zh + rb - 0.01)), "chuck")
    return battery + handle + body + chuck


def _marker(rng, tag):
    lb, r = rng.uniform(0.1, 0.12), rng.uniform(0.0075, 0.0095)
    body = tag(along_x(cyl(lb, r)), "body")
    cap = along_x(cyl(0.035, r + 0.001)).translate((lb - 0.005, 0, 0))
    cap += box(0.025, 0.003, 0.004, center=(lb + 0.012, 0, r + 0.002))
    return body + tag(cap, "cap")


def _tape(rng, tag):
    ro, h = rng.uniform(0.045, 0.055), rng.uniform(0.04, 0.05)
    ring = CrossSection.circle(ro, SEGMENTS) - CrossSection.circle(ro - rng.uniform(0.012, 0.016), SEGMENTS)
    return tag(Manifold.extrude(ring, h), None)


def _compact_drill(rng, tag):
    lb, rb = rng.uniform(0.1, 0.115), rng.uniform(0.03, 0.034)
    battery = tag(rounded_box(0.075, 0.072, 0.05, 0.008, center=(0, 0, 0.025)), "battery pack")
    handle = tag(rounded_box(0.034, 0.03, 0.09, 0.009, center=(0.0, 0, 0.09)), "handle")
    zc = 0.13 + rb - 0.008
    body = tag(rod_x(lb, rb, x0=-0.04, z=zc), "body")
    chuck = tag(rod_x(0.05, 0.02, 0.012, x0=lb - 0.042, z=zc), "chuck")
    return battery + handle + body + chuck


def _hammer(rng, tag):
    length, r = rng.uniform(0.19, 0.21), rng.uniform(0.012, 0.0135)
    hs, hl = rng.uniform(0.025, 0.028), rng.uniform(0.09, 0.1)
    handle = tag(rod_x(length, r, r * 0.9, x0=-length + 0.004, z=hs / 2, segments=20).scale((1.0, 0.85, 1.0)),
                 "handle")
    head = box(hs, hl, hs, center=(hs / 2, 0.0, hs / 2))
    head += Manifold.cylinder(0.02, hs / 2 + 0.001, hs / 2, 24).rotate((-90.0, 0, 0)).translate((hs / 2, hl / 2, hs / 2))
    return handle + tag(head, "head")


def _mallet(rng, tag):
    length, rh, hl = rng.uniform(0.17, 0.19), rng.uniform(0.028, 0.032), rng.uniform(0.08, 0.09)
    head = tag(Manifold.cylinder(hl, rh, rh, SEGMENTS).rotate((90.0, 0, 0)).translate((0, hl / 2, rh)), "head")
    # the handle slopes down from the head to rest on its end
    handle = tag(capsule((0.0, 0.0, rh), (-length, 0.0, 0.011), 0.011, 20), "handle")
    return head + handle


def _pliers(rng, tag):
    length, lj = rng.uniform(0.1, 0.115), rng.uniform(0.04, 0.05)
    handles = Manifold()
    for side in (-1.0, 1.0):
        # cushioned grips, 17 mm thick, far enough apart for a finger between them
        handles += capsule((-0.006, side * 0.004, 0.0085), (-length, side * 0.032, 0.0085), 0.0085, 16)
    jaws = Manifold.batch_hull([box(0.006, 0.024, 0.016, center=(0.0, 0, 0.008)),
                                box(0.004, 0.008, 0.012, center=(lj, 0, 0.006))])
    jaws += cyl(0.016, 0.011)
    return tag(handles, "handle") + tag(jaws, "jaws")


def _flashlight(rng, tag):
    lb, rb, rh = rng.uniform(0.11, 0.13), rng.uniform(0.014, 0.016), rng.uniform(0.022, 0.025)
    body = tag(rod_x(lb, rb, x0=-lb, z=rh), "body")
    head = tag(rod_x(0.012, rb + 0.002, rh, x0=-0.002, z=rh) + rod_x(0.03, rh, x0=0.01, z=rh), "head")
    # lying, it touches the table with its tail and the head's rim
    tilt = np.rad2deg(np.arcsin((rh - rb) / (lb + 0.04)))
    return (body + head).rotate((0.0, -tilt, 0.0))


def _glue_gun(rng, tag):
    lb, rb, hh = rng.uniform(0.12, 0.135), rng.uniform(0.022, 0.025), rng.uniform(0.09, 0.1)
    handle = tag(rounded_box(0.032, 0.028, hh, 0.008).rotate((0, -14.0, 0)).translate((0.0, 0, hh / 2 + 0.002)),
                 "handle")
    handle += tag(rounded_box(0.05, 0.04, 0.012, 0.004, center=(-0.008, 0, 0.006)), "handle")  # the foot
    zc = hh + rb - 0.01
    body = tag(rod_x(lb, rb, x0=-0.05, z=zc), "body")
    nozzle = tag(rod_x(0.034, 0.0085, 0.0035, x0=lb - 0.052, z=zc, segments=20), "nozzle")
    return handle + body + nozzle


def _paintbrush(rng, tag):
    lh, rh = rng.uniform(0.12, 0.135), rng.uniform(0.0075, 0.0085)
    z = 0.011
    handle = rod_x(lh, rh, rh * 0.8, x0=-lh, z=z, segments=20) + rod_x(0.025, 0.011, x0=0.0, z=z)
    bristles = rounded_box(0.04, rng.uniform(0.028, 0.034), 0.0135, 0.003, center=(0.042, 0, z))
    return tag(handle, "handle") + tag(bristles, "bristles")


def _stubby_screwdriver(rng, tag):
    lh, rh, ls = rng.uniform(0.045, 0.055), rng.uniform(0.017, 0.019), rng.uniform(0.03, 0.04)
    handle = tag(along_x(Manifold.cylinder(lh, rh * 0.9, rh, 8)).translate((-lh, 0, rh)), "handle")
    shaft = tag(rod_x(ls + 0.005, 0.003, x0=-0.005, z=rh, segments=16), "shaft")
    return handle + shaft


SHAPES = {
    "scissors": _scissors, "screwdriver": _screwdriver, "power_drill": _power_drill, "marker": _marker,
    "tape": _tape, "compact_drill": _compact_drill, "hammer": _hammer, "mallet": _mallet, "pliers": _pliers,
    "flashlight": _flashlight, "glue_gun": _glue_gun, "paintbrush": _paintbrush,
    "stubby_screwdriver": _stubby_screwdriver,
}

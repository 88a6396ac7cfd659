"""Food and toy family: fruit, vegetables, packaged food, toys, small electronics."""

from __future__ import annotations

import numpy as np
from manifold3d import Manifold

from rgtools.synth.library.primitives import (
    SEGMENTS,
    along_x,
    box,
    capsule,
    cyl,
    ellipsoid,
    rod_x,
    rounded_box,
    sphere,
)


def _banana(rng, tag):
    radius, arc, r_max = rng.uniform(0.1, 0.13), np.deg2rad(rng.uniform(60, 80)), rng.uniform(0.016, 0.02)
    n = 9
    angles = np.linspace(-arc / 2, arc / 2, n)
    centers = [(radius * np.cos(a), radius * np.sin(a), 0.0) for a in angles]
    radii = r_max * (0.35 + 0.65 * np.sin(np.linspace(0.0, np.pi, n)) ** 0.6)
    spheres = [sphere(float(rk), c) for rk, c in zip(radii, centers, strict=True)]
    flesh = Manifold()
    for a, b in zip(spheres[:-1], spheres[1:], strict=True):
        flesh += Manifold.batch_hull([a, b])
    end = np.array(centers[-1])
    tangent = np.array([-np.sin(angles[-1]), np.cos(angles[-1]), 0.0])
    stem = Manifold.batch_hull([sphere(0.004, tuple(end)), sphere(0.0035, tuple(end + 0.022 * tangent))])
    return tag(flesh, "flesh") + tag(stem, "stem")


def _toy_dog(rng, tag):
    s = rng.uniform(0.85, 1.15)
    body = tag(ellipsoid(0.06 * s, 0.03 * s, 0.03 * s).translate((0, 0, 0.06 * s)), "body")
    body += tag(along_x(cyl(0.035 * s, 0.005 * s)).rotate((0, -30.0, 0)).translate((-0.085 * s, 0, 0.065 * s)),
                "body")
    legs = Manifold()
    for x in (-0.035, 0.035):
        for y in (-0.017, 0.017):
            legs += cyl(0.062 * s, 0.008 * s).translate((x * s, y * s, 0))
    head = sphere(0.026 * s, (0.068 * s, 0, 0.092 * s)) + ellipsoid(0.02 * s, 0.013 * s, 0.012 * s).translate(
        (0.09 * s, 0, 0.085 * s))
    return body + tag(legs, "legs") + tag(head, "head")


def _cracker_box(rng, tag):
    sx, sy, sz = rng.uniform(0.15, 0.17), rng.uniform(0.05, 0.065), rng.uniform(0.19, 0.22)
    return tag(box(sx, sy, sz, center=(0, 0, sz / 2)), None)


def _soup_can(rng, tag):
    return tag(cyl(rng.uniform(0.095, 0.105), rng.uniform(0.031, 0.035)), None)


def _ball(rng, tag):
    return tag(sphere(rng.uniform(0.03, 0.045)), None)


def _peach(rng, tag):
    r = rng.uniform(0.028, 0.033)
    return tag(ellipsoid(r, r * 0.97, r * 0.92), None)


def _pear(rng, tag):
    r = rng.uniform(0.03, 0.036)
    return tag(Manifold.batch_hull([sphere(r), sphere(0.6 * r, (0, 0, 1.45 * r))]), None)


def _orange(rng, tag):
    r = rng.uniform(0.034, 0.04)
    return tag(ellipsoid(r, r, 0.93 * r), None)


def _strawberry(rng, tag):
    r = rng.uniform(0.015, 0.019)
    return tag(Manifold.batch_hull([sphere(r), sphere(0.35 * r, (1.7 * r, 0, 0))]), None)


def _mouse(rng, tag):
    a, b, c = rng.uniform(0.055, 0.062), rng.uniform(0.029, 0.033), rng.uniform(0.033, 0.04)
    dome = ellipsoid(a, b, c) ^ box(0.2, 0.2, 0.1, center=(0, 0, 0.05))
    return tag(dome, None)


def _teddy_bear(rng, tag):
    s = rng.uniform(0.9, 1.1)
    body = ellipsoid(0.034 * s, 0.03 * s, 0.04 * s).translate((0, 0, 0.042 * s))
    for y in (-1.0, 1.0):
        body += ellipsoid(0.022 * s, 0.012 * s, 0.011 * s).translate((0.022 * s, y * 0.017 * s, 0.011 * s))  # legs
        body += capsule((0.0, y * 0.026 * s, 0.06 * s), (0.012 * s, y * 0.04 * s, 0.035 * s), 0.009 * s)  # arms
    head = sphere(0.027 * s, (0.004 * s, 0, 0.1 * s))
    head += ellipsoid(0.012 * s, 0.011 * s, 0.009 * s).translate((0.027 * s, 0, 0.096 * s))
    for y in (-1.0, 1.0):
        head += sphere(0.009 * s, (0.0, y * 0.02 * s, 0.122 * s))
    return tag(body, "body") + tag(head, "head")


def _toy_car(rng, tag):
    length, wheel_r = rng.uniform(0.1, 0.115), rng.uniform(0.013, 0.015)
    body = rounded_box(length, 0.045, 0.026, 0.006, center=(0, 0, wheel_r + 0.01))
    body += rounded_box(0.5 * length, 0.04, 0.022, 0.008, center=(-0.006, 0, wheel_r + 0.03))
    wheels = Manifold()
    for x in (-0.33 * length, 0.33 * length):
        wheels += Manifold.cylinder(0.09, 0.004, 0.004, 12).rotate((90.0, 0, 0)).translate((x, 0.045, wheel_r))
        for y in (-1.0, 1.0):
            wheels += Manifold.cylinder(0.016, wheel_r, wheel_r, 24).rotate((90.0, 0, 0)).translate(
                (x, y * 0.0225 + (0.016 if y > 0 else 0.0), wheel_r))
    return tag(body, "body") + tag(wheels, "wheels")


def _rubber_duck(rng, tag):
    s = rng.uniform(0.9, 1.1)
    body = ellipsoid(0.046 * s, 0.033 * s, 0.03 * s).translate((0, 0, 0.028 * s)) ^ box(0.2, 0.2, 0.2, center=(0, 0, 0.102))
    body += ellipsoid(0.014 * s, 0.012 * s, 0.012 * s).translate((-0.04 * s, 0, 0.04 * s))  # the tail
    head = sphere(0.023 * s, (0.022 * s, 0, 0.066 * s))
    head += ellipsoid(0.015 * s, 0.011 * s, 0.006 * s).translate((0.045 * s, 0, 0.062 * s))  # the beak
    return tag(body, "body") + tag(head, "head")


def _toy_robot(rng, tag):
    s = rng.uniform(0.9, 1.1)
    body = box(0.04 * s, 0.03 * s, 0.045 * s, center=(0, 0, 0.0525 * s))
    for y in (-1.0, 1.0):
        body += box(0.016 * s, 0.013 * s, 0.032 * s, center=(0, y * 0.009 * s, 0.016 * s))  # legs
        body += box(0.013 * s, 0.012 * s, 0.038 * s, center=(0, y * 0.027 * s, 0.055 * s))  # arms
    head = rounded_box(0.032 * s, 0.03 * s, 0.028 * s, 0.004, center=(0, 0, 0.089 * s))
    head += cyl(0.012 * s, 0.002).translate((0, 0, 0.102 * s)) + sphere(0.004, (0, 0, 0.115 * s))
    return tag(body, "body") + tag(head, "head")


def _stapler(rng, tag):
    length = rng.uniform(0.135, 0.15)
    # the base sticks out 4.5 cm in front of the arm and is 17 mm thick: room to pinch it from above
    base = tag(rounded_box(length, 0.036, 0.017, 0.004, center=(0, 0, 0.0085)), "base")
    top = rounded_box(length - 0.045, 0.03, 0.017, 0.006, center=(-0.0225, 0, 0.0335))
    top += box(0.022, 0.03, 0.03, center=(-length / 2 + 0.012, 0, 0.025))  # the hinge block
    return base + tag(top, "top")


def _alarm_clock(rng, tag):
    r = rng.uniform(0.04, 0.045)
    zc = r + 0.01
    body = Manifold.cylinder(0.034, r, r, SEGMENTS).rotate((90.0, 0, 0)).translate((0, 0.017, zc))
    for x in (-0.6 * r, 0.6 * r):
        body += cyl(0.014, 0.006).translate((x, 0, 0))  # the feet
    bells = Manifold()
    for angle in (-38.0, 38.0):
        a = np.deg2rad(angle)
        center = (np.sin(a) * (r + 0.004), 0.0, zc + np.cos(a) * (r + 0.004))
        dome = sphere(0.018) ^ box(0.04, 0.04, 0.04, center=(0, 0, 0.02))
        bells += dome.rotate((0.0, angle, 0.0)).translate(center)
    return tag(body, "body") + tag(bells, "bells")


def _game_controller(rng, tag):
    w = rng.uniform(0.1, 0.11)
    body = rounded_box(0.05, w, 0.024, 0.008, center=(0, 0, 0.014))
    for y in (-1.0, 1.0):
        body += capsule((0.0, y * (w / 2 - 0.014), 0.013), (-0.04, y * (w / 2 - 0.006), 0.012), 0.012, 20)
    return tag(body, None)


def _apple(rng, tag):
    r = rng.uniform(0.036, 0.04)
    body = ellipsoid(r, r, 0.9 * r).translate((0, 0, 0.9 * r)) ^ box(0.2, 0.2, 0.2, center=(0, 0, 0.103))
    stem = Manifold.cylinder(0.018, 0.003, 0.0025, 12).rotate((0.0, 12.0, 0.0)).translate((0, 0, 1.8 * r - 0.004))
    return tag(body, "body") + tag(stem, "stem")


def _carrot(rng, tag):
    length, r = rng.uniform(0.14, 0.16), rng.uniform(0.015, 0.017)
    root = tag(rod_x(length, r, 0.004, x0=0.0, z=r, segments=24), "root")
    leaves = Manifold()
    for angle in (-18.0, 0.0, 18.0):
        leaves += Manifold.cylinder(0.045, 0.0055, 0.004, 12).rotate((0.0, -90.0, 0.0)).rotate((0, 0, angle)).translate(
            (0.004, 0, r))
    tilt = np.rad2deg(np.arctan((r - 0.004) / length))
    return (root + tag(leaves, "leaves")).rotate((0.0, tilt, 0.0))


def _mustard_bottle(rng, tag):
    w, d, h = rng.uniform(0.058, 0.064), rng.uniform(0.038, 0.042), rng.uniform(0.13, 0.145)
    body = Manifold.batch_hull([rounded_box(w, d, h - 0.03, 0.012, center=(0, 0, (h - 0.03) / 2)),
                                cyl(0.01, 0.016).translate((0, 0, h - 0.012))])
    cap = cyl(0.016, 0.0165).translate((0, 0, h - 0.004)) + cyl(0.02, 0.011, 0.004).translate((0, 0, h + 0.011))
    return tag(body, "body") + tag(cap, "cap")


def _chips_can(rng, tag):
    r, h = rng.uniform(0.036, 0.039), rng.uniform(0.2, 0.225)
    return tag(cyl(h, r) + cyl(0.01, r + 0.002).translate((0, 0, h - 0.004)), None)


def _lemon(rng, tag):
    a = rng.uniform(0.034, 0.038)
    nubs = Manifold.batch_hull([sphere(0.007, (-a - 0.003, 0, 0)), sphere(0.007, (a + 0.003, 0, 0))])
    return tag(ellipsoid(a, 0.027, 0.026) + (nubs ^ ellipsoid(a + 0.008, 0.012, 0.012)), None)


SHAPES = {
    "banana": _banana, "toy_dog": _toy_dog, "cracker_box": _cracker_box, "soup_can": _soup_can, "ball": _ball,
    "peach": _peach, "pear": _pear, "orange": _orange, "strawberry": _strawberry, "mouse": _mouse,
    "teddy_bear": _teddy_bear, "toy_car": _toy_car, "rubber_duck": _rubber_duck, "toy_robot": _toy_robot,
    "stapler": _stapler, "alarm_clock": _alarm_clock, "game_controller": _game_controller, "apple": _apple,
    "carrot": _carrot, "mustard_bottle": _mustard_bottle, "chips_can": _chips_can, "lemon": _lemon,
}

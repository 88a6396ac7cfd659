"""Kitchen family: mugs, cups, knives, plates, bowls, cookware, bottles for drinks."""

from __future__ import annotations

from manifold3d import Manifold

from rgtools.synth.library.primitives import (
    box,
    cyl,
    ellipsoid,
    extrude,
    revolve,
    rod_x,
    rounded_box,
    sphere,
    torus,
)


def _mug(rng, tag):
    r, h = rng.uniform(0.035, 0.045), rng.uniform(0.08, 0.105)
    wall, base, rim_h = 0.005, 0.007, 0.008
    body = tag(cyl(h - rim_h, r), "body")
    rim = tag(cyl(rim_h, r).translate((0, 0, h - rim_h)), "rim")
    major = min(rng.uniform(0.022, 0.03), h / 2 - 0.012)
    handle = tag(torus(major, 0.006).rotate((90.0, 0.0, 0.0)).translate((r, 0, h / 2)), "handle")
    cut_body = tag(cyl(h - rim_h - base, r - wall).translate((0, 0, base)), "body")
    cut_rim = tag(cyl(rim_h + 0.01, r - wall).translate((0, 0, h - rim_h)), "rim")
    return (body + rim + handle) - (cut_body + cut_rim)


def _cup(rng, tag):
    r0, h = rng.uniform(0.027, 0.034), rng.uniform(0.08, 0.11)
    r1 = r0 + rng.uniform(0.01, 0.017)
    wall, base, rim_h = 0.004, 0.006, 0.008

    def radius(z):
        return r0 + (r1 - r0) * z / h

    zr = h - rim_h
    body = tag(cyl(zr, r0, radius(zr)), "body")
    rim = tag(cyl(rim_h, radius(zr), r1).translate((0, 0, zr)), "rim")
    cut_body = tag(cyl(zr - base, radius(base) - wall, radius(zr) - wall).translate((0, 0, base)), "body")
    cut_rim = tag(cyl(rim_h + 0.01, radius(zr) - wall, radius(h + 0.01) - wall).translate((0, 0, zr)), "rim")
    return (body + rim) - (cut_body + cut_rim)


def _knife(rng, tag):
    lh, lb, bw = rng.uniform(0.09, 0.11), rng.uniform(0.1, 0.13), rng.uniform(0.018, 0.026)
    handle = tag(_rounded_box_ht(lh, 0.021, 0.022, 0.005, x=-lh / 2), "handle")
    # the blade leaves the handle near its top: lying on the table it stands 11-13 mm high, so a gripper can
    # pinch its tip without its fingers reaching into the table
    blade_poly = [(-0.006, -bw / 2), (0.75 * lb, -bw / 2), (lb, bw / 2), (-0.006, bw / 2)]
    blade = tag(extrude(blade_poly, 0.0022, 0.0115), "blade")
    return handle + blade


def _rounded_box_ht(sx: float, sy: float, sz: float, radius: float, x: float = 0.0) -> Manifold:
    """Rounded box resting on z = 0, centred at (x, 0)."""
    return rounded_box(sx, sy, sz, radius, center=(x, 0, sz / 2))


def _dish(rng, tag):
    rad, h = rng.uniform(0.085, 0.115), rng.uniform(0.036, 0.042)
    r_in = rad - 0.8 * h
    # a deep plate whose wall rises at about 40° from the vertical: a gripper closing across the wall
    # (inside the well and outside) clears both the table and the border
    solid = revolve([(0.0, 0.0), (r_in, 0.0), (rad, h), (rad - 0.005, h), (r_in - 0.002, 0.008), (0.0, 0.008)])
    top = box(1.0, 1.0, 1.0, center=(0, 0, h - 0.011 + 0.5))
    return tag(solid - top, "body") + tag(solid ^ top, "rim")


def _mug_like(tag, r0: float, r1: float, h: float, major: float, minor: float = 0.0065,
              wall: float = 0.005, base: float = 0.007, rim_h: float = 0.008) -> Manifold:
    """A mug: a (possibly tapered, radius r0 at the bottom to r1 at the top) open vessel with a ring
    handle on +x; parts handle, rim (top band) and body."""

    def radius(z):
        return r0 + (r1 - r0) * z / h

    zr = h - rim_h
    body = tag(cyl(zr, r0, radius(zr)), "body")
    rim = tag(cyl(rim_h, radius(zr), r1).translate((0, 0, zr)), "rim")
    x_handle = radius(h / 2)
    handle = tag(torus(major, minor).rotate((90.0, 0.0, 0.0)).translate((x_handle, 0, h / 2)), "handle")
    cut_body = tag(cyl(zr - base, radius(base) - wall, radius(zr) - wall).translate((0, 0, base)), "body")
    cut_rim = tag(cyl(rim_h + 0.01, radius(zr) - wall, radius(h + 0.01) - wall).translate((0, 0, zr)), "rim")
    return (body + rim + handle) - (cut_body + cut_rim)


def _squat_mug(rng, tag):
    r, h = rng.uniform(0.046, 0.05), rng.uniform(0.058, 0.066)
    return _mug_like(tag, r, r, h, min(rng.uniform(0.018, 0.022), h / 2 - 0.01), 0.007)


def _conical_mug(rng, tag):
    r0, h = rng.uniform(0.027, 0.031), rng.uniform(0.09, 0.1)
    return _mug_like(tag, r0, r0 + rng.uniform(0.014, 0.018), h, rng.uniform(0.024, 0.028))


def _chef_knife(rng, tag):
    lh, lb, bw = rng.uniform(0.1, 0.115), rng.uniform(0.12, 0.135), rng.uniform(0.036, 0.044)
    handle = tag(_rounded_box_ht(lh, 0.025, 0.026, 0.007, x=-lh / 2), "handle")
    bolster = box(0.012, 0.024, 0.016, center=(0.004, 0, 0.013))
    # a wide blade that tapers to a point, its spine in line with the handle's top
    blade_poly = [(-0.004, -bw / 2), (0.55 * lb, -bw / 2 + 0.004), (lb, bw / 2 - 0.004), (lb - 0.004, bw / 2),
                  (-0.004, bw / 2)]
    blade = extrude(blade_poly, 0.0025, 0.0125)
    return handle + tag(bolster + blade, "blade")


def _travel_mug(rng, tag):
    r, h = rng.uniform(0.036, 0.04), rng.uniform(0.14, 0.16)
    body = tag(cyl(h, r * 0.9, r), "body")
    lid = cyl(0.022, r + 0.002, r).translate((0, 0, h - 0.002))
    lid += box(0.018, 0.012, 0.008, center=(r * 0.45, 0, h + 0.022))
    return body + tag(lid, "lid")


def _wine_glass(rng, tag):
    rb, hb = rng.uniform(0.03, 0.034), rng.uniform(0.012, 0.014)
    zs = hb + rng.uniform(0.05, 0.062)
    R = rng.uniform(0.036, 0.041)
    base = tag(cyl(hb, rb, rb - 0.004), "base")
    stem = tag(cyl(zs - hb + 0.004, 0.0048, 0.0042).translate((0, 0, hb - 0.002)), "stem")
    outer = revolve([(0.0, zs - 0.002), (0.007, zs - 0.002), (0.026, zs + 0.012), (R, zs + 0.042),
                     (0.88 * R, zs + 0.084), (0.0, zs + 0.084)])
    inner = revolve([(0.0, zs + 0.005), (0.022, zs + 0.014), (R - 0.003, zs + 0.042),
                     (0.88 * R - 0.003, zs + 0.09), (0.0, zs + 0.09)])
    return base + stem + tag(outer - inner, "bowl")


def _frying_pan(rng, tag):
    r0, h = rng.uniform(0.046, 0.05), rng.uniform(0.034, 0.04)
    r1 = r0 + 0.012
    pan = revolve([(0.0, 0.0), (r0, 0.0), (r1, h), (r1 - 0.005, h), (r0 - 0.004, 0.005), (0.0, 0.005)])
    length = rng.uniform(0.088, 0.098)
    handle = rod_x(length, 0.0085, 0.0075, x0=r1 - 0.008, z=h - 0.009, segments=16).scale((1.0, 1.1, 1.0))
    return tag(pan, "body") + tag(handle, "handle")


def _teapot(rng, tag):
    a = rng.uniform(0.043, 0.047)
    c = 0.85 * a
    body = ellipsoid(a, a, c).translate((0, 0, c)) ^ box(0.2, 0.2, 0.2, center=(0, 0, 0.106))
    lid = cyl(0.012, 0.55 * a, 0.5 * a).translate((0, 0, 2 * c - 0.008)) + sphere(0.0095, (0, 0, 2 * c + 0.01))
    spout = Manifold.cylinder(0.062, 0.012, 0.0065, 20).rotate((0.0, -48.0, 0.0)).translate((-0.55 * a, 0, 0.55 * c))
    handle = torus(rng.uniform(0.024, 0.027), 0.0065).rotate((90.0, 0.0, 0.0)).scale((1.0, 1.0, 1.15))
    return (tag(body, "body") + tag(lid, "lid") + tag(spout, "spout")
            + tag(handle.translate((0.92 * a, 0, 1.05 * c)), "handle"))


def _pitcher(rng, tag):
    r, h = rng.uniform(0.042, 0.046), rng.uniform(0.14, 0.16)
    outer = cyl(h, r, r * 0.94)
    inner = cyl(h, r - 0.004, r * 0.94 - 0.004).translate((0, 0, 0.006))
    handle = torus(rng.uniform(0.036, 0.04), 0.0075).rotate((90.0, 0.0, 0.0)).scale((0.75, 1.0, 1.5))
    return tag(outer, "body") + tag(handle.translate((r, 0, h * 0.55)), "handle") - tag(inner, "body")


def _bowl(rng, tag):
    rf, R, h = rng.uniform(0.03, 0.035), rng.uniform(0.06, 0.066), rng.uniform(0.05, 0.06)
    solid = revolve([(0.0, 0.0), (rf, 0.0), (rf + 0.004, 0.006), (R, h), (R - 0.005, h), (rf - 0.002, 0.011),
                     (0.0, 0.011)])
    top = box(1.0, 1.0, 1.0, center=(0, 0, h - 0.012 + 0.5))
    return tag(solid - top, "body") + tag(solid ^ top, "rim")


def _rolling_pin(rng, tag):
    lr, r, lh = rng.uniform(0.12, 0.13), rng.uniform(0.024, 0.027), rng.uniform(0.04, 0.045)
    roller = tag(rod_x(lr, r, x0=-lr / 2), "roller")
    handles = (rod_x(lh + 0.004, 0.011, 0.0115, x0=lr / 2 - 0.002, z=r, segments=20)
               + rod_x(lh + 0.004, 0.0115, 0.011, x0=-lr / 2 - lh - 0.002, z=r, segments=20))
    return roller + tag(handles, "handle")


def _spray_bottle(rng, tag):
    w, d, h = rng.uniform(0.062, 0.07), rng.uniform(0.042, 0.048), rng.uniform(0.15, 0.165)
    body = tag(rounded_box(w, d, h, 0.012, center=(0, 0, h / 2)) + cyl(0.018, 0.014).translate((0, 0, h - 0.004)),
               "body")
    head = box(0.055, 0.026, 0.03, center=(0.012, 0, h + 0.028))
    head += box(0.012, 0.016, 0.034, center=(0.03, 0, h - 0.0))
    return body + tag(head, "trigger")


def _salt_shaker(rng, tag):
    r, h = rng.uniform(0.02, 0.023), rng.uniform(0.065, 0.075)
    return tag(cyl(h, r, r * 0.9) + ellipsoid(r * 0.9, r * 0.9, 0.012).translate((0, 0, h)), None)


def _water_bottle(rng, tag):
    r, h = rng.uniform(0.032, 0.036), rng.uniform(0.17, 0.185)
    body = tag(revolve([(0.0, 0.0), (r, 0.0), (r, 0.72 * h), (0.014, h), (0.0, h)]), "body")
    return body + tag(cyl(0.022, 0.016).translate((0, 0, h - 0.004)), "cap")


def _beer_bottle(rng, tag):
    r, h = rng.uniform(0.029, 0.032), rng.uniform(0.195, 0.21)
    body = tag(revolve([(0.0, 0.0), (r, 0.0), (r, 0.55 * h), (0.012, 0.78 * h), (0.012, h), (0.0, h)]), "body")
    return body + tag(cyl(0.009, 0.0145).translate((0, 0, h - 0.002)), "cap")


SHAPES = {
    "mug": _mug, "cup": _cup, "knife": _knife, "dish": _dish, "squat_mug": _squat_mug,
    "conical_mug": _conical_mug, "chef_knife": _chef_knife, "travel_mug": _travel_mug, "wine_glass": _wine_glass,
    "frying_pan": _frying_pan, "teapot": _teapot, "pitcher": _pitcher, "bowl": _bowl,
    "rolling_pin": _rolling_pin, "spray_bottle": _spray_bottle, "salt_shaker": _salt_shaker,
    "water_bottle": _water_bottle, "beer_bottle": _beer_bottle,
}

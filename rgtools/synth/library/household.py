"""Household family: bathroom and cleaning bottles, tubes, brushes."""

from __future__ import annotations

from manifold3d import Manifold

from rgtools.synth.library.primitives import (
    along_x,
    box,
    capsule,
    cyl,
    revolve,
    rounded_box,
)


def _toothpaste(rng, tag):
    lb, r = rng.uniform(0.13, 0.17), rng.uniform(0.015, 0.019)
    disc = along_x(cyl(0.004, r))
    crimp = box(0.008, 2.6 * r, 0.002, center=(lb, 0, 0))
    body = tag(Manifold.batch_hull([disc, crimp]), "body")
    cap = tag(along_x(cyl(0.018, 0.009)).translate((-0.017, 0, 0)), "cap")
    return (body + cap).scale((1.0, 1.0, 0.75))


def _shampoo_bottle(rng, tag):
    w, d, h = rng.uniform(0.06, 0.075), rng.uniform(0.035, 0.045), rng.uniform(0.15, 0.19)
    body = tag(rounded_box(w, d, h, 0.012, center=(0, 0, h / 2)), "body")
    cap = cyl(0.026, 0.014).translate((0, 0, h - 0.004))
    cap += box(0.02, 0.012, 0.008, center=(0.006, 0, h + 0.024))
    return body + tag(cap, "cap")


def _soap_bottle(rng, tag):
    r, h = rng.uniform(0.028, 0.034), rng.uniform(0.1, 0.13)
    body = tag(cyl(h, r).scale((1.0, rng.uniform(0.6, 0.75), 1.0)), "body")
    cap = cyl(0.006, 0.015).translate((0, 0, h - 0.002)) + cyl(0.02, 0.011).translate((0, 0, h + 0.003))
    return body + tag(cap, "cap")


def _cleanser_bottle(rng, tag):
    r, h = rng.uniform(0.03, 0.037), rng.uniform(0.16, 0.2)
    body = tag(revolve([(0.0, 0.0), (r, 0.0), (r, 0.72 * h), (0.4 * r, h), (0.0, h)]), "body")
    cap = tag(cyl(0.032, 0.4 * r + 0.002, 0.005).translate((0, 0, h - 0.004)), "cap")
    return body + cap


def _pump_bottle(rng, tag):
    r, h = rng.uniform(0.03, 0.038), rng.uniform(0.11, 0.14)
    body = tag(revolve([(0.0, 0.0), (r, 0.0), (r, 0.85 * h), (0.45 * r, h), (0.0, h)]), "body")
    pump = cyl(0.032, 0.008).translate((0, 0, h - 0.004))
    pump += cyl(0.014, 0.013).translate((0, 0, h + 0.026))
    pump += box(0.036, 0.008, 0.008, center=(0.02, 0, h + 0.034))
    return body + tag(pump, "pump")


def _conditioner_bottle(rng, tag):
    w, d, h = rng.uniform(0.056, 0.064), rng.uniform(0.033, 0.038), rng.uniform(0.14, 0.165)
    # stands upside down on its wide flip cap, the body narrowing to a shoulder just above it
    cap = tag(rounded_box(0.046, 0.03, 0.026, 0.006, center=(0, 0, 0.013)), "cap")
    body = Manifold.batch_hull([rounded_box(0.05, 0.03, 0.01, 0.004, center=(0, 0, 0.029)),
                                rounded_box(w, d, h - 0.05, 0.013, center=(0, 0, 0.045 + (h - 0.05) / 2))])
    return cap + tag(body, "body")


def _cream_tube(rng, tag):
    h, r = rng.uniform(0.12, 0.14), rng.uniform(0.017, 0.019)
    cap = tag(cyl(0.021, 0.0145, 0.0135), "cap")
    disc = cyl(0.004, r).translate((0, 0, 0.019))
    crimp = box(2.5 * r, 0.003, 0.008, center=(0, 0, h))
    return cap + tag(Manifold.batch_hull([disc, crimp]), "body")


def _mouthwash_bottle(rng, tag):
    w, d, h = rng.uniform(0.072, 0.08), rng.uniform(0.048, 0.054), rng.uniform(0.16, 0.18)
    body = Manifold.batch_hull([rounded_box(w, d, h - 0.03, 0.014, center=(0, 0, (h - 0.03) / 2)),
                                cyl(0.03, 0.017).translate((0, 0, h - 0.035))])
    return tag(body, "body") + tag(cyl(0.03, 0.021).translate((0, 0, h - 0.004)), "cap")


def _toothbrush(rng, tag):
    lh = rng.uniform(0.13, 0.145)
    # a chunky rubber grip, 17 mm thick lying on the table: thick enough to pinch from above
    handle = tag(rounded_box(lh, 0.018, 0.017, 0.004, center=(-lh / 2, 0, 0.0085)), "handle")
    head = rounded_box(0.028, 0.013, 0.012, 0.004, center=(0.012, 0, 0.006))
    head += box(0.024, 0.011, 0.013, center=(0.013, 0, 0.0175))  # the bristles, up
    return handle + tag(head, "head")


def _hairbrush(rng, tag):
    lh, wh = rng.uniform(0.1, 0.11), rng.uniform(0.05, 0.056)
    handle = tag(capsule((0.0, 0.0, 0.012), (-lh, 0.0, 0.011), 0.011, 20), "handle")
    head = rounded_box(0.078, wh, 0.02, 0.008, center=(0.045, 0, 0.01))
    head += rounded_box(0.066, wh - 0.01, 0.016, 0.003, center=(0.045, 0, 0.026))
    return handle + tag(head, "head")


def _sponge(rng, tag):
    sx, sy = rng.uniform(0.09, 0.1), rng.uniform(0.06, 0.066)
    h = rng.uniform(0.025, 0.03)
    foam = rounded_box(sx, sy, h, 0.004)
    pad = box(sx - 0.002, sy - 0.002, 0.008, center=(0, 0, -h / 2))  # the scouring layer underneath
    return tag(foam + pad, None)


SHAPES = {
    "toothpaste": _toothpaste, "shampoo_bottle": _shampoo_bottle, "soap_bottle": _soap_bottle,
    "cleanser_bottle": _cleanser_bottle, "pump_bottle": _pump_bottle, "conditioner_bottle": _conditioner_bottle,
    "cream_tube": _cream_tube, "mouthwash_bottle": _mouthwash_bottle, "toothbrush": _toothbrush,
    "hairbrush": _hairbrush, "sponge": _sponge,
}

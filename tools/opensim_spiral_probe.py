#!/usr/bin/env python3
"""Where OpenSim 4.6 puts a WrapCylinder's tangent points when the path has more
than one wrap surface (how `wrap::spiral`'s slide was pinned down).

A synthetic model: one body welded to ground, a WrapCylinder at the body origin
(radius 0.055 m, length 0.1 m, quadrant -y, as Rajagopal's GasLat_at_shank_r),
a two-point PathActuator (its ends given in the cylinder's frame), and either
that cylinder alone or also a second cylinder 5 m away that the path never
touches. With one PathWrap OpenSim places the tangent points without the 0.1
degree slide (WrapResult.singleWrap); with two it slides them. The printed z
(along the axis) of both tangent points is what legforce's `wrap::spiral` must
reproduce; x and y do not change in the slide.

The default ends are Rajagopal 2016's gaslat_r at posture 0 of
tests/fixtures/opensim_legs_rajagopal2016.json (right leg), in the shank
cylinder's frame; there OpenSim gives z = -0.0212758861 / -0.0171335023 alone
and -0.0201411943 / -0.0158958729 with the second wrap; the older form of
the loop (an acos angle, both helix points taken before either tangent point
moved) gives -0.0203627227 / -0.0161634738, legforce's `wrap::spiral` gives
OpenSim's.

Run with the OpenSim venv:
    python tools/opensim_spiral_probe.py [x1 y1 z1 x2 y2 z2]
"""

import sys

import opensim as osim


def tangent_points(p1, p2, second_wrap):
    model = osim.Model()
    ground = model.getGround()
    body = osim.Body("b", 1.0, osim.Vec3(0), osim.Inertia(1))
    model.addBody(body)
    model.addJoint(osim.WeldJoint("w", ground, body))
    cyl = osim.WrapCylinder()
    cyl.setName("cyl")
    cyl.set_radius(0.055)
    cyl.set_length(0.1)
    cyl.set_quadrant("-y")
    cyl.setFrame(body)
    body.addWrapObject(cyl)
    act = osim.PathActuator()
    act.setName("a")
    act.addNewPathPoint("p1", ground, osim.Vec3(*p1))
    act.addNewPathPoint("p2", body, osim.Vec3(*p2))
    model.addForce(act)
    path = osim.GeometryPath.safeDownCast(act.updPath())
    path.addPathWrap(cyl)
    if second_wrap:
        far = osim.WrapCylinder()
        far.setName("far")
        far.set_radius(0.01)
        far.set_length(0.01)
        far.set_translation(osim.Vec3(5, 5, 5))
        far.setFrame(body)
        body.addWrapObject(far)
        path.addPathWrap(far)
    state = model.initSystem()
    model.realizePosition(state)
    length = act.getLength(state)
    current = path.getCurrentPath(state)
    points = [current.get(i).getLocation(state) for i in range(current.getSize())]
    return length, [[p[0], p[1], p[2]] for p in points[1:-1]]


def main():
    if len(sys.argv) == 7:
        v = [float(x) for x in sys.argv[1:]]
        p1, p2 = v[:3], v[3:]
    else:
        p1 = [0.07872646810453074, -0.04161057650830272, -0.03559740069608312]
        p2 = [-0.34113540420353305, 0.0022523301281475983, 0.05824523251768753]
    for second in (False, True):
        length, tangents = tangent_points(p1, p2, second)
        label = "two wraps" if second else "one wrap "
        print("%s: length %.12f m, tangent points %s" % (label, length, tangents))


if __name__ == "__main__":
    main()

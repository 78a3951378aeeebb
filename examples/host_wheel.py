#!/usr/bin/env python3
"""A Python host that owns a wheel's motion and uses grit only as the soil (the Python twin of
examples/host_wheel/main.cpp): each host step it tells the soil where the wheel is and how it moves,
advances the soil over the step, reads the soil's wrench on the wheel, and integrates the wheel's
vertical motion with it. Once settled, the soil's mean vertical force equals the wheel's load.

usage: PYTHONPATH=<prefix>/lib/python3/dist-packages python3 examples/host_wheel.py WHEEL_MESH [seconds]
"""
import sys

import numpy as np

import grit


def main(mesh, roll=1.0):
    soil = grit.Soil(threads=1)
    sand = soil.add_material("sand", 2500, 1e7, 0.3)
    steel = soil.add_material("wheel", rigid=True)
    soil.set_pair(sand, sand, 0.5, 0.5, 0.1)
    soil.set_pair(sand, steel, 0.5, 0.5, 0.05)
    L, B, r = 0.4, 0.08, 0.004  # bin (m) and grain radius (m)
    for point, normal in [((0, 0, 0), (0, 0, 1)), ((0, 0, 0), (1, 0, 0)), ((L, 0, 0), (-1, 0, 0)),
                          ((0, 0, 0), (0, 1, 0)), ((0, B, 0), (0, -1, 0))]:
        soil.add_plane(point, normal, steel)
    rng = np.random.default_rng(12345)
    sizes = [soil.add_sphere_template(r * (0.9 + 0.05 * k)) for k in range(5)]
    pitch = 2.4 * r
    for iz in range(10):
        for iy in range(int(B / pitch)):
            for ix in range(int(L / pitch)):
                jitter = 0.05 * rng.random(2)
                soil.add_particle(sizes[rng.integers(5)], sand,
                                  ((ix + 0.5 + jitter[0]) * pitch, (iy + 0.5 + jitter[1]) * pitch, (iz + 0.6) * pitch))
    print(f"grit {grit.__version__}: {soil.particle_count} particles, soil time step {soil.time_step:.3e} s")
    soil.advance(0.4)  # settle
    p = soil.particles()
    surface = float(np.max(p["sphere_position"][:, 2] + p["sphere_radius"]))

    R, mass, g, speed, slip = 0.05, 0.51, 9.81, 0.05, 0.2  # m, kg, m/s^2, m/s, -
    vertices, triangles = grit.read_mesh(mesh, 0.5)
    wheel = soil.add_body(vertices, triangles, steel)
    x, z, vz = np.array([0.1, 0.5 * B]), surface + R, 0.0
    omega = speed / (R * (1 - slip))
    q = np.array([1.0, 0, 0, 0])
    h = 10 * soil.time_step  # the host's step: 10 soil steps
    fz, fx = [], []
    t = 0.0
    while t < roll:
        soil.set_body_state(wheel, (x[0], x[1], z), q, velocity=(speed, 0, vz), angular_velocity=(0, omega, 0))
        soil.advance(h)
        force, _torque = soil.body_wrench(wheel)
        state = soil.body_state(wheel)  # moved on over the step at its velocity
        x, z, q = state["position"][:2], state["position"][2], state["orientation"]
        vz += (force[2] / mass - g) * h  # the host's own dynamics: free to sink
        if t > 0.5 * roll:
            fz.append(force[2])
            fx.append(force[0])
        t += h
    print(f"rolled {x[0] - 0.1:.3f} m: mean soil force Fz {np.mean(fz):.4f} N on a load of {mass * g:.4f} N, "
          f"Fx {np.mean(fx):.4f} N, sinkage {surface + R - z:.4f} m")
    print(f"load_balance {np.mean(fz) / (mass * g):.5f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 1.0)

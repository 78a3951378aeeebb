"""The Python module as a host program uses it (pytest; PYTHONPATH names the module's folder and
GRIT_SOURCE_DIR the source tree). A Python loop owns a wheel's and a plate's motion and reads their
soil forces; checked against the weight they carry and Hertz's rebound."""
import math
import os

import numpy as np
import pytest

import grit

SRC = os.environ.get("GRIT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def test_version_and_errors():
    assert grit.__version__.count(".") == 2
    a, b = grit.Soil(), grit.Soil()
    m = b.add_material("sand", 2500, 1e7, 0.3)
    with pytest.raises(grit.Error, match="handle of another Soil"):
        a.add_plane((0, 0, 0), (0, 0, 1), m)
    with pytest.raises(grit.Error, match="unknown material 'clay'"):
        a.find_material("clay")
    with pytest.raises(grit.Error, match=r"\(n, 3\)"):
        b.add_body(np.zeros((3, 2)), np.zeros((1, 3), dtype=int), m)


@pytest.mark.parametrize("fraction", [0.05, 0.02])
def test_plate_driven_into_sphere_rebounds_it(fraction):
    """An elastic sphere at rest, a rigid plate driven up at V by the Python loop: the sphere leaves
    at (1 + e) V (e = 0.5 here, which also needs the plate's velocity in the dampers)."""
    soil = grit.Soil(gravity=(0, 0, 0), rayleigh_fraction=fraction,
                     contact_settings={"normal_tension": "allow"})
    al = soil.add_material("al_oxide", 4000, 3.8e11, 0.23)
    plate_mat = soil.add_material("plate", rigid=True)
    soil.set_pair(al, plate_mat, 0.5, 0.0)
    soil.set_pair(al, al, 0.5, 0.0)
    r, V = 0.0025, 1.0
    soil.add_particle(soil.add_sphere_template(r), al, (0, 0, r))
    verts = np.array([[-0.02, -0.02, 0], [0.02, -0.02, 0], [0.02, 0.02, 0], [-0.02, 0.02, 0]])
    plate = soil.add_body(verts, np.array([[0, 1, 2], [0, 2, 3]]), plate_mat)
    z, dt = -1e-5, soil.time_step
    impulse = 0.0
    for _ in range(1500):
        soil.set_body_state(plate, (0, 0, z), velocity=(0, 0, V))
        soil.advance(5 * dt)
        z = soil.body_state(plate)["position"][2]
        impulse += soil.body_wrench(plate)[0][2] * 5 * dt
    m = 4000 * 4 / 3 * math.pi * r ** 3
    assert soil.particles()["velocity"][0, 2] == pytest.approx(1.5 * V, rel=3e-3)
    assert -impulse == pytest.approx(1.5 * m * V, rel=3e-3)


def test_python_loop_carries_a_wheel_on_the_soil():
    """A wheel (the rover wheel mesh at half size) whose vertical motion the Python loop integrates
    under gravity and the soil's force settles on a layer of spheres: the soil then carries its
    weight."""
    soil = grit.Soil(rayleigh_fraction=0.2)
    sand = soil.add_material("sand", 2500, 1e7, 0.3)
    steel = soil.add_material("steel", rigid=True)
    soil.set_pair(sand, sand, 0.3, 0.5, 0.1)
    soil.set_pair(sand, steel, 0.3, 0.5, 0.1)
    soil.add_plane((0, 0, 0), (0, 0, 1), steel)
    r = 0.005
    t = soil.add_sphere_template(r)
    for i in range(16):
        for j in range(10):
            soil.add_particle(t, sand, (-0.08 + 2.05 * r * i, -0.05 + 2.05 * r * j, r))
    soil.advance(0.05)
    vertices, triangles = grit.read_mesh(os.path.join(SRC, "meshes", "rover_wheel.obj"), 0.5)
    assert vertices.shape[1] == 3 and triangles.shape[1] == 3
    assert np.ptp(vertices[:, 0]) == pytest.approx(0.1, rel=1e-3)  # D = 0.1 m at half size
    wheel = soil.add_body(vertices, triangles, steel)
    mass, g, R = 0.2, 9.81, 0.05
    z, vz = 2 * r + R + 1e-4, 0.0
    h = 10 * soil.time_step
    forces = []
    for k in range(3000):
        soil.set_body_state(wheel, (0, 0, z), velocity=(0, 0, vz))
        soil.advance(h)
        fz = soil.body_wrench(wheel)[0][2]
        vz += (fz / mass - g) * h - 0.5 * vz * h / 0.01  # light damping of the host's own
        z += vz * h
        if k >= 2000:
            forces.append(fz)
    assert np.mean(forces) == pytest.approx(mass * g, rel=0.02)
    assert z < 2 * r + R  # resting in the soil's surface, not above it


def test_scene_soil_matches_run_scene_and_result_reads_back(tmp_path):
    scene = os.path.join(SRC, "tests", "scenes", "chung_ooi_3_restitution.yaml")
    run = grit.run_scene(scene, str(tmp_path / "run"))
    assert run["exit_code"] == 0
    result = grit.read_result(run["result"])
    vz = result["timeseries"]["particle0_vz"]
    assert isinstance(vz, np.ndarray) and vz[0] == pytest.approx(-3.9)
    assert vz[-1] == pytest.approx(1.95, abs=0.01)
    assert result["snapshots"][-1]["position"].shape == (1, 3)
    soil = grit.Soil.from_scene(scene)
    soil.step(run["steps"])
    assert soil.state_hash == run["state_hash"]
    p = soil.particles()
    assert p["position"].shape == (1, 3) and p["orientation"].shape == (1, 4)
    assert p["velocity"][0, 2] == pytest.approx(vz[-1], rel=1e-12)

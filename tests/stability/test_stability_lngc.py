"""Integration with the parametric LNGC hull, the prismatic tanks and the bundled MPLS20 case:
upright hydrostatics from the clipped closed hull against the wetted-surface hydrostatics of
offload.hydrostatics (a separate implementation), and the ``offload stability`` command."""

import json

import numpy as np
import pytest

hulls = pytest.importorskip("offload.geometry.hulls")


@pytest.fixture(scope="module")
def lngc():
    return hulls.lngc_hull("coarse")


def test_upright_hydrostatics_match_wetted_surface_integrals(lngc):
    from offload.hydrostatics.restoring import hydrostatics
    from offload.stability.initial import initial_stability
    from offload.stability.righting_arm import floating_body

    # the faces of the closed hull below the waterline (all vertices at z <= 0): the same
    # polyhedron for both codes
    closed = lngc.closed
    below = np.all(closed.vertices[closed.faces][:, :, 2] <= 1e-9, axis=1)
    h = hydrostatics(closed.extract_faces(np.nonzero(below)[0]))
    rho = 998.2
    cog = (h.center_of_buoyancy[0], 0.0, 2.0)  # G above B: the upright equilibrium is at even keel
    body = floating_body(lngc.closed, rho * h.volume, cog, rho=rho)
    ini = initial_stability(body)
    # same polyhedron (the closed hull's waterline row lies exactly at z = 0), two integrations:
    # agreement to round-off and the 1e-11 volume / 1e-10 L trim tolerances
    assert abs(ini.trim) < 1e-9
    assert ini.waterline_above_keel == pytest.approx(h.draft, abs=1e-7)
    assert ini.displacement_volume == pytest.approx(h.volume, rel=1e-12)
    assert ini.kb == pytest.approx(h.center_of_buoyancy[2] + h.draft, abs=1e-7)
    assert ini.bm == pytest.approx(h.transverse_metacentric_radius, rel=1e-8)
    assert ini.bm_long == pytest.approx(h.longitudinal_metacentric_radius, rel=1e-8)
    assert ini.waterplane_area == pytest.approx(h.waterplane_area, rel=1e-9)
    np.testing.assert_allclose(ini.centre_of_buoyancy, h.center_of_buoyancy, atol=1e-7)


def test_cli_stability_json_and_plot(tmp_path):
    pytest.importorskip("offload.case")
    from click.testing import CliRunner

    from offload.cli.main import cli

    png = tmp_path / "gz.png"
    res = CliRunner().invoke(cli, ["stability", "mpls20", "--vessel", "lngc", "--condition", "lng30",
                                   "--fidelity", "coarse", "--step", "5", "--json", "--plot", str(png)])
    assert res.exit_code == 0, res.output
    d = json.loads(res.output)
    # thesis eq. 3.2 with the case's four 38.3 x 35.8 m free surfaces at 7.83 m (above the bottom
    # chamfer: full breadth), rho_T = 435: GG' = 4 * 435 * 38.3 * 35.8^3 / 12 / (rho nabla)
    gg = 4 * 435 * 38.3 * 35.8**3 / 12 / (998.2 * d["displacement_m3"])
    # 1e-6: the free surfaces are cut at the solved equilibrium (draft and trim converged to about
    # 1e-8 m), not exactly at the upright filling height
    assert d["free_surface_correction_m"] == pytest.approx(gg, rel=1e-6)
    assert d["gm0_corrected_m"] == pytest.approx(d["gm0_m"] - gg, rel=1e-6)
    assert len(d["heel_deg"]) == len(d["gz_m"]) == len(d["gz_no_free_surface_m"])
    assert d["angle_max_gz_deg"] < d["without_free_surface"]["angle_max_gz_deg"]
    assert set(d["imo_criteria"]) >= {"area_0_30", "area_0_40", "area_30_40", "gz_at_30_or_more",
                                      "angle_max_gz", "gm0", "all_passed"}
    assert png.stat().st_size > 10_000


def test_cli_bad_angle_is_an_input_error():
    from offload.cli.main import main

    with pytest.raises(SystemExit) as exc:
        main(["stability", "mpls20", "--vessel", "lngc", "--condition", "lng30", "--max-heel", "200"])
    assert exc.value.code == 2

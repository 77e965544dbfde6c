"""The coupled modes of the bundled tandem study: the fast path against the dense eigenproblem (issue 24).

Four identical tanks make clusters of nearly equal eigenvalues of which one combination moves the
ships; the fast path's inverse iteration once settled on another and lost the lng05 tank mode at
0.907 rad/s (offload.motions.modes.natural_modes). Every filling's modes, on the case's own grid
(coarse meshes, 46 frequencies): the same count, frequencies and damping ratios as the dense path
to the eigensolver's round-off (frequency 1e-9 relative, damping ratio 1e-9 absolute).
"""

from __future__ import annotations

import warnings

import pytest

import offload.studies.seakeeping as seakeeping
from offload.case import load_case
from offload.errors import PhysicsWarning
from offload.studies.transfer import _study, _sweep_modes

pytestmark = pytest.mark.slow


def test_every_filling_has_the_dense_paths_modes(monkeypatch, tmp_path):
    case = load_case("mpls20")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PhysicsWarning)
        st = _study(case, "tandem", progress=False, cache_dir=tmp_path)
    fast = _sweep_modes(st)
    plain = seakeeping.natural_modes
    monkeypatch.setattr(seakeeping, "natural_modes", lambda system, r, **kw: plain(system, r, dense=True, **kw))
    dense = _sweep_modes(st)
    assert sum(len(m) for m in dense.values()) > 200
    for label, modes in dense.items():
        got = fast[label]
        assert [m.dominant_dof for m in got] == [m.dominant_dof for m in modes], label
        for a, b in zip(got, modes):
            assert a.omega == pytest.approx(b.omega, rel=1e-9), label
            assert abs(a.damping_ratio - b.damping_ratio) <= 1e-9, label

"""The pipeline benchmark's bookkeeping: solve windows attributed to stages, and the extrapolation."""

from __future__ import annotations

import pytest

from benchmarks.bench_pipeline import extrapolate, stage_bem_seconds


def test_windows_are_attributed_to_the_stage_they_fall_in():
    stages = {"a": 10.0, "b": 5.0, "c": 20.0}  # a: [100, 110], b: [110, 115], c: [115, 135]
    windows = [(101.0, 103.0), (104.0, 109.0), (112.0, 114.0), (120.0, 130.0)]
    assert stage_bem_seconds(stages, windows, 100.0) == pytest.approx({"a": 7.0, "b": 2.0, "c": 10.0})


def test_a_window_across_a_stage_boundary_is_split():
    bem = stage_bem_seconds({"a": 10.0, "b": 10.0}, [(108.0, 113.0)], 100.0)
    assert bem == pytest.approx({"a": 2.0, "b": 3.0})


def test_extrapolation_scales_only_the_solves():
    # 4 of 46 frequencies: 30 s of solves become 30 * 46 / 4; the other 10 s stay
    out = extrapolate({"s": 40.0, "t": 5.0}, {"s": 30.0, "t": 0.0}, 4, 46)
    assert out == pytest.approx({"s": 10.0 + 30.0 * 46 / 4, "t": 5.0})
    # the full grid is its own extrapolation
    assert extrapolate({"s": 40.0}, {"s": 30.0}, 46, 46) == {"s": 40.0}

"""The paperfold Python module against the CLI it wraps: same reports, same files, same [code] errors."""
import json
import os
import subprocess
import threading
import time
import warnings

import numpy as np
import pytest

import paperfold

CLI = os.environ.get("PAPERFOLD_CLI", "paperfold")
ASSETS = os.environ.get("PAPERFOLD_ASSETS", "assets")


def cli_report(scene_path, *args):
    out = subprocess.run([CLI, "fold", scene_path, "--report", "-", *args], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def same_values(a, b, key=""):
    """Equal, with float round-off allowed (the report's JSON text is parsed on both sides)."""
    if isinstance(a, dict):
        assert list(a) == list(b), key
        for k in a:
            if not k.endswith("_ms"):  # times differ run to run
                same_values(a[k], b[k], key + "." + k)
    elif isinstance(a, list):
        assert len(a) == len(b), key
        for i, (x, y) in enumerate(zip(a, b)):
            same_values(x, y, f"{key}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert a == pytest.approx(b, rel=1e-9, abs=1e-12), key
    else:
        assert a == b, key


def test_fold_gives_numpy_arrays_of_the_mesh():
    scene = paperfold.example("cylinder", 48)
    f = paperfold.fold(scene.pattern, scene.contour)
    m, k, e = len(f.vertices), len(f.triangles), len(f.edges)
    assert f.vertices.shape == (m, 3) and f.vertices.dtype == np.float64
    assert f.uv.shape == (m, 2) and f.uv.dtype == np.float64
    assert f.triangles.shape == (k, 3) and np.issubdtype(f.triangles.dtype, np.integer)
    assert f.edges.shape == (e, 2)
    assert f.edge_rel_error.shape == (e,) and f.edge_class.shape == (e,)
    assert f.triangles.min() == 0 and f.triangles.max() == m - 1
    # The first n vertices are the contour, exactly; the uv are the pattern coordinates.
    n = len(scene.pattern)
    np.testing.assert_allclose(f.vertices[:n], scene.contour, atol=1e-12)
    np.testing.assert_allclose(f.uv[:n], scene.pattern, atol=1e-12)
    # Edge errors are what the arrays say: |L - L̄| / L̄.
    a, b = f.edges[:, 0], f.edges[:, 1]
    L = np.linalg.norm(f.vertices[a] - f.vertices[b], axis=1)
    Lbar = np.linalg.norm(f.uv[a] - f.uv[b], axis=1)
    np.testing.assert_allclose(f.edge_rel_error, np.abs(L - Lbar) / Lbar, atol=1e-9)
    assert set(f.edge_class.tolist()) <= {0, 1, 2, 3}
    assert (f.edge_class != 0).any()  # the cylinder's rulings are creases or flat edges
    assert f.report["vertices"] == m and f.report["triangles"] == k
    # Plain lists work as array-likes.
    g = paperfold.fold(scene.pattern.tolist(), scene.contour.tolist())
    np.testing.assert_allclose(g.vertices, f.vertices)


@pytest.mark.parametrize("name", ["curved-fold", "letter-u", "creased-accordion"])
def test_report_has_exactly_the_cli_keys_and_values(tmp_path, name):
    scene = paperfold.example(name, 64)
    path = str(tmp_path / "scene.json")
    scene.save(path)
    ours = paperfold.fold_scene(paperfold.load(path)).report
    same_values(ours, cli_report(path))
    # And a level, as --level does.
    same_values(paperfold.fold_scene(paperfold.load(path)).level(1).report, cli_report(path, "--level", "1"))


def test_options_by_their_fold_options_names(tmp_path):
    scene = paperfold.example("compressed", 48)
    assert paperfold.fold_scene(scene).report["curved_folds"] > 0
    straight = paperfold.fold_scene(scene, curved_folds=False, kinked_folds=False)
    assert straight.report["curved_folds"] == 0 and straight.report["kinked_folds"] == 0
    path = str(tmp_path / "scene.json")
    scene.save(path)
    same_values(paperfold.fold_scene(paperfold.load(path), curved_folds=False, kinked_folds=False).report,
                cli_report(path, "--curved-folds=false", "--kinked-folds=false"))
    assert paperfold.fold(scene.pattern, scene.contour, max_depth=1).report["depth"] <= 1
    assert set(paperfold.OPTIONS) == set(scene.settings)


def test_sharp_creases_curve_in_the_pattern_and_match_the_cli(tmp_path):
    scene = paperfold.example("curved-fold", 96)
    f = paperfold.fold_scene(scene)
    assert f.report["curved_creases"] >= 1
    assert any(s["kind"] == "curved_crease" for s in f.report["splits"])
    off = paperfold.fold_scene(scene, sharp_creases=False)
    assert off.report["curved_creases"] == 0
    path = str(tmp_path / "scene.json")
    scene.save(path)
    same_values(paperfold.fold_scene(paperfold.load(path), sharp_crease_samples=6).report,
                cli_report(path, "--sharp-crease-samples", "6"))


@pytest.mark.parametrize("options, text", [
    ({"bogus": 1}, "unknown option bogus"),
    ({"sharp_crease_gain": 2.0}, "sharp_crease_gain = 2 is outside"),
    ({"max_depth": -3}, "max_depth = -3 is outside"),
    ({"max_depth": 2.5}, "whole number"),
    ({"curved_folds": 1}, "takes True or False"),
    ({"length_tolerance": "small"}, "takes a number"),
])
def test_bad_options_raise_bad_option(options, text):
    scene = paperfold.example("accordion", 32)
    with pytest.raises(paperfold.Error) as e:
        paperfold.fold_scene(scene, **options)
    assert e.value.code == "bad_option"
    assert str(e.value).startswith("[bad_option]: ") and text in str(e.value)


def test_bad_input_raises_error_a_value_error_with_the_cli_code():
    assert issubclass(paperfold.Error, ValueError)
    bowtie = [[0, 0], [1, 1], [1, 0], [0, 1]]
    with pytest.raises(paperfold.Error) as e:
        paperfold.fold(bowtie, [[x, y, 0] for x, y in bowtie])
    assert e.value.code == "self_intersecting" and str(e.value).startswith("[self_intersecting]: ")
    with pytest.raises(ValueError) as e:  # caught as the ValueError it is
        paperfold.fold([[0, 0], [1, 0], [0, 1]], [[0, 0, 0], [1, 0, 0]])
    assert e.value.code == "count_mismatch"
    with pytest.raises(paperfold.Error) as e:
        paperfold.fold([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert e.value.code == "bad_shape" and "pattern must have shape (n, 2), not (3, 3)" in str(e.value)
    with pytest.raises(paperfold.Error) as e:
        paperfold.fold("not points", [[0, 0, 0]])
    assert e.value.code == "bad_shape"
    with pytest.raises(paperfold.Error) as e:
        paperfold.fold([[0, 0], [1, 0], [0, float("nan")]], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert e.value.code == "non_finite"
    with pytest.raises(paperfold.Error) as e:
        paperfold.example("no-such-example")
    assert e.value.code == "unknown_example"


def test_levels_step_through_the_recursion():
    scene = paperfold.example("curved-fold", 64)
    f = paperfold.fold_scene(scene)
    n = len(scene.pattern)
    assert f.depth >= 2 and len(f.vertices) > n  # the bent folds add interior points
    flat = f.level(0)
    assert flat.level_index == 0 and flat.report["level"] == 0
    # Level 0 is the contour's own triangulation: no point but the contour points, no split.
    assert len(flat.vertices) == n
    np.testing.assert_allclose(flat.vertices, scene.contour, atol=1e-12)
    assert flat.report["splits"] == [] or len(flat.report["splits"]) <= len(f.report["splits"])
    sizes = [len(f.level(k).triangles) for k in range(f.depth + 1)]
    assert sizes == sorted(sizes) and sizes[-1] == len(f.triangles)
    with pytest.warns(paperfold.Warning, match="beyond the depth"):
        full = f.level(f.depth + 5)
    np.testing.assert_array_equal(full.triangles, f.triangles)


def test_save_by_extension_as_the_cli_writes(tmp_path):
    scene = paperfold.example("oblique-fold", 48)
    path = str(tmp_path / "scene.json")
    scene.save(path)
    f = paperfold.fold_scene(paperfold.load(path))  # the scene the CLI reads, to the last bit
    for ext in ["obj", "glb", "ply", "fold", "svg"]:
        ours, theirs = tmp_path / f"ours.{ext}", tmp_path / f"cli.{ext}"
        f.save(str(ours))
        subprocess.run([CLI, "fold", path, "-o", str(theirs)], check=True, capture_output=True)
        assert ours.read_bytes() == theirs.read_bytes(), ext
    f.save(str(tmp_path / "tex.obj"), textured=True)
    assert (tmp_path / "tex.mtl").exists() and (tmp_path / "tex.png").exists()
    with pytest.raises(paperfold.Error) as e:
        f.save(str(tmp_path / "mesh.stl"))
    assert e.value.code == "unknown_extension"
    assert not (tmp_path / "mesh.stl").exists()
    with pytest.raises(paperfold.Error) as e:
        f.save(str(tmp_path / "t.obj"), texture=str(tmp_path / "no-such.png"))
    assert e.value.code == "bad_image"
    with pytest.raises(OSError):
        f.save(str(tmp_path / "no-such-dir" / "x.obj"))


def test_load_reads_json_fold_and_svg(tmp_path):
    scene = paperfold.example("l-bracket", 48)
    f = paperfold.fold_scene(scene)
    scene.save(str(tmp_path / "s.json"))
    f.save(str(tmp_path / "s.fold"))
    f.save(str(tmp_path / "s.svg"))
    from_json = paperfold.load(str(tmp_path / "s.json"))
    np.testing.assert_allclose(from_json.pattern, scene.pattern)
    np.testing.assert_allclose(from_json.contour, scene.contour)
    assert from_json.settings == scene.settings
    from_fold = paperfold.load(str(tmp_path / "s.fold"))
    assert from_fold.pattern.shape[1] == 2 and from_fold.contour.shape[1] == 3
    assert len(from_fold.creases) > 0
    folded = paperfold.fold_scene(from_fold)
    assert folded.report["max_rel_edge_error"] < 1e-3
    with pytest.warns(paperfold.Warning, match="flat_only"):  # an SVG has no 3D positions
        from_svg = paperfold.load(str(tmp_path / "s.svg"))
    # The SVG draws the mountain and valley creases (flat triangulation edges are not strokes).
    assert len(from_svg.creases) == sum(c["assignment"] in "MV" for c in from_fold.creases) > 0
    assert {c["assignment"] for c in from_svg.creases} <= {"M", "V"}
    with pytest.raises(paperfold.Error) as e:
        paperfold.load(str(tmp_path / "missing.json"))
    assert str(e.value).startswith("[")
    (tmp_path / "bad.json").write_text("{ not json")
    with pytest.raises(paperfold.Error):
        paperfold.load(str(tmp_path / "bad.json"))


def test_scene_is_built_and_edited_from_arrays():
    base = paperfold.example("accordion", 32)
    s = paperfold.Scene(base.pattern, base.contour, name="mine", max_depth=3)
    assert s.name == "mine" and s.settings["max_depth"] == 3
    with pytest.warns(paperfold.Warning, match="depth_limit"):
        assert paperfold.fold_scene(s).report["depth"] <= 3
    s.contour = base.contour * 2.0  # every chord stretched: folded anyway, with warnings
    with pytest.warns(paperfold.Warning, match="stretch"):
        f = paperfold.fold_scene(s)
    assert f.warnings and all(w.startswith("[") for w in f.warnings)
    with pytest.raises(paperfold.Error) as e:
        s.pattern = np.zeros((4, 3))
    assert e.value.code == "bad_shape"
    np.testing.assert_array_equal(s.pattern, base.pattern)  # the last good value kept


def test_drag_is_the_cli_drag(tmp_path):
    scene = paperfold.example("accordion", 48)
    path, out = str(tmp_path / "s.json"), str(tmp_path / "dragged.json")
    scene.save(path)
    dragged, report = paperfold.drag(scene, [0], by=(0.0, 0.0, 0.2), steps=10)
    cli = json.loads(subprocess.run([CLI, "drag", path, "--point", "0", "--by=0,0,0.2", "--steps", "10", "-o", out],
                                    check=True, capture_output=True, text=True).stdout)
    assert list(report) == list(cli)
    for k in ["max_edge_error", "max_chord_stretch", "reach_error", "max_move", "points", "inserted", "steps"]:
        same_values(report[k], cli[k], k)
    np.testing.assert_allclose(dragged.contour, paperfold.load(out).contour, atol=1e-9)
    assert report["max_edge_error"] < 0.02  # paper mode keeps the sheet
    with pytest.raises(paperfold.Error) as e:
        paperfold.drag(scene, 0, by=(0, 0, 1), mode="rubber")
    assert e.value.code == "bad_mode"
    with pytest.raises(paperfold.Error) as e:
        paperfold.drag(scene, 999, by=(0, 0, 1))
    assert e.value.code == "bad_index"
    with pytest.raises(paperfold.Error) as e:
        paperfold.drag(scene, 0)
    assert e.value.code == "missing_move"


def test_the_gil_is_released_while_folding():
    scene = paperfold.example("curved-fold", 2000)
    span = {}

    def work():
        span["start"] = time.perf_counter()
        paperfold.fold_scene(scene)
        span["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    inside = [x for x in ticks if span["start"] < x < span["end"]]
    assert span["end"] - span["start"] > 0.02, "the fold is long enough to see"
    # Python ran in this thread while the fold ran in the other one.
    assert len(inside) >= 5, (len(inside), span["end"] - span["start"])


def test_animate_is_the_cli_animate(tmp_path):
    scene = paperfold.example("opening-accordion", 64)
    assert len(scene.keyframes) == 3
    path = str(tmp_path / "s.json")
    scene.save(path)
    a = paperfold.animate(paperfold.load(path), fps=12)
    n_frames = round((scene.keyframes[-1][0] - scene.keyframes[0][0]) * 12) + 1
    assert a.frames.shape == (n_frames, len(a.uv), 3)
    np.testing.assert_allclose(a.times, np.arange(n_frames) / 12.0 + scene.keyframes[0][0])
    cli = json.loads(subprocess.run([CLI, "animate", path, "--fps", "12", "--report", "-"], check=True,
                                    capture_output=True, text=True).stdout)
    ours = a.report
    assert list(ours) == list(cli)
    for k in ["frames", "fps", "topology_changes", "method", "hinges", "vertices", "triangles"]:
        assert ours[k] == cli[k], k
    assert ours["max_max_rel_edge_error"] < 1e-9  # every frame an exact sheet
    # Edge lengths of every frame are the pattern's.
    t = a.triangles
    for f in a.frames[:: max(1, n_frames // 4)]:
        for i, j in [(0, 1), (1, 2), (2, 0)]:
            L = np.linalg.norm(f[t[:, i]] - f[t[:, j]], axis=1)
            Lbar = np.linalg.norm(a.uv[t[:, i]] - a.uv[t[:, j]], axis=1)
            np.testing.assert_allclose(L, Lbar, rtol=1e-9, atol=1e-12)
    a.save(str(tmp_path / "a.glb"))
    a.save(str(tmp_path / "a.fold"))
    a.save(str(tmp_path / "seq" / "f_%03d.obj"))
    assert (tmp_path / "seq" / f"f_{n_frames - 1:03d}.obj").exists()
    with pytest.raises(paperfold.Error) as e:
        a.save(str(tmp_path / "a.obj"))
    assert e.value.code == "unknown_extension"
    # Keyframes are edited as (time, contour) pairs; bad ones raise the CLI's codes.
    keys = scene.keyframes
    scene.keyframes = [keys[0], (keys[0][0], keys[1][1])]
    with pytest.raises(paperfold.Error) as e:
        paperfold.animate(scene)
    assert e.value.code == "keyframe_order"
    with pytest.raises(paperfold.Error) as e:
        paperfold.animate(paperfold.example("accordion", 32))
    assert e.value.code == "no_keyframes"


CREASE_SVG = (
    '<svg><rect stroke="#000" width="10" height="10"/>'
    '<line stroke="#00f" stroke-opacity="0.5" x1="5" y1="0" x2="5" y2="10"/>'
    '<line stroke="#f00" stroke-opacity="0.5" x1="0" y1="5" x2="5" y2="5"/>'
    '<line stroke="#00f" stroke-opacity="0.5" x1="5" y1="5" x2="10" y2="5"/></svg>'
)


def test_a_crease_pattern_folds_by_its_fold_amount_as_the_cli_does(tmp_path):
    path = tmp_path / "cp.svg"
    path.write_text(CREASE_SVG)
    scene = paperfold.load(str(path))
    flat = paperfold.fold_scene(scene, fold_amount=0.0)
    assert flat.report["fold_amount"] == 0.0
    assert flat.report["max_rel_edge_error"] == 0.0
    half = paperfold.fold_scene(scene, fold_amount=0.5)
    assert half.report["fold_amount"] == 0.5
    assert half.report["converged"] is True
    assert half.report["max_rel_edge_error"] < 1e-6
    same_values(half.report, cli_report(str(path), "--fold-amount", "0.5"))
    with pytest.raises(paperfold.Error) as e:
        paperfold.fold_scene(scene, fold_amount=1.5)
    assert e.value.code == "bad_option"


def test_holes_are_read_folded_saved_and_set_as_the_cli_does(tmp_path):
    scene = paperfold.example("frame-fold", 64)
    assert len(scene.holes) == 1
    pattern, contour = scene.holes[0]
    assert pattern.shape[1] == 2 and contour.shape == (len(pattern), 3)
    path = str(tmp_path / "frame.json")
    scene.save(path)
    again = paperfold.load(path)
    np.testing.assert_array_equal(again.holes[0][0], pattern)
    same_values(paperfold.fold_scene(again).report, cli_report(path))
    # A hole set from arrays; one off the sheet is refused with the CLI's code.
    square = paperfold.Scene([[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    square.holes = [([[0.3, 0.3], [0.7, 0.3], [0.5, 0.7]], [[0.3, 0.3, 0], [0.7, 0.3, 0], [0.5, 0.7, 0]])]
    assert paperfold.fold_scene(square).report["triangles"] == 4 + 3
    square.holes = [([[0.3, 0.3], [1.7, 0.3], [0.5, 0.7]], [[0.3, 0.3, 0], [1.7, 0.3, 0], [0.5, 0.7, 0]])]
    with pytest.raises(paperfold.Error, match=r"\[hole_outside\]"):
        paperfold.fold_scene(square)


def test_pieces_are_set_folded_saved_and_read_as_the_cli_does(tmp_path):
    # Two unit squares side by side, the second stood up: one scene of two pieces.
    square = paperfold.Scene([[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    square.pieces = [([[2, 0], [3, 0], [3, 1], [2, 1]], [[2, 0, 0], [3, 0, 0], [3, 0, 1], [2, 0, 1]])]
    assert len(square.pieces) == 1 and square.pieces[0][2] == []
    folded = paperfold.fold_scene(square)
    assert folded.report["triangles"] == 4
    assert folded.report["max_rel_edge_error"] < 1e-12
    path = str(tmp_path / "two.json")
    square.save(path)
    again = paperfold.load(path)
    np.testing.assert_array_equal(again.pieces[0][1], square.pieces[0][1])
    same_values(paperfold.fold_scene(again).report, cli_report(path))
    # Pieces that overlap are refused with the CLI's code.
    square.pieces = [([[0.5, 0], [1.5, 0], [1.5, 1], [0.5, 1]], [[0.5, 0, 0], [1.5, 0, 0], [1.5, 1, 0], [0.5, 1, 0]])]
    with pytest.raises(paperfold.Error, match=r"\[pieces_overlap\]"):
        paperfold.fold_scene(square)


def test_cuts_are_set_folded_and_saved_as_the_cli_does(tmp_path):
    # A slit from the left edge's middle to the centre, its upper lip lifted with the flap above it
    # (turned 90 degrees about the line x = 0.5).
    pattern = [[0, 0], [0.5, 0], [1, 0], [1, 1], [0.5, 1], [0, 1], [0, 0.75], [0, 0.25]]
    def lifted(x, y):
        return [0.5, y, 0.5 - x] if (x < 0.5 and y > 0.5) else [x, y, 0]
    scene = paperfold.Scene(pattern, [lifted(x, y) for x, y in pattern])
    # The left lip (above the slit, walking in) is the flap's; the right one lies flat.
    scene.cuts = [([[0, 0.5], [0.5, 0.5]], [[0.5, 0.5, 0.5], [0.5, 0.5, 0]], [[0, 0.5, 0], [0.5, 0.5, 0]])]
    assert len(scene.cuts) == 1
    folded = paperfold.fold_scene(scene)
    assert folded.report["max_rel_edge_error"] < 1e-12
    path = str(tmp_path / "slit.json")
    scene.save(path)
    same_values(paperfold.fold_scene(paperfold.load(path)).report, cli_report(path))
    scene.cuts = [([[0.2, 0.5], [1.5, 0.5]], [[0.2, 0.5, 0], [1.5, 0.5, 0]], [[0.2, 0.5, 0], [1.5, 0.5, 0]])]
    with pytest.raises(paperfold.Error, match=r"\[cut_outside\]"):
        paperfold.fold_scene(scene)


def test_a_further_piece_is_dragged_by_its_index_as_the_cli_does(tmp_path):
    scene = paperfold.example("two-sheets", 48)
    dragged, report = paperfold.drag(scene, [0], by=(0, 0, 0.05), piece=1, steps=5)
    np.testing.assert_array_equal(dragged.contour, scene.contour)  # the first piece stays
    assert abs(dragged.pieces[0][1][0][2] - scene.pieces[0][1][0][2] - 0.05) < 1e-3
    with pytest.raises(paperfold.Error, match=r"\[bad_piece\]"):
        paperfold.drag(scene, [0], by=(0, 0, 0.05), piece=2)

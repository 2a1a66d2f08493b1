"""Shipped data files are parsed once per process, an edited file is read again, and a world
reload that keeps the renderer gives exactly the state a fresh SimRobot's load gives."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from engine import yamlfile
from engine.paths import rules_dir, shipped_cases_dir
from engine.retain.teach import TeachRules
from engine.retrieve.features import FeatureModel
from engine.reuse.users import UserStore
from engine.rtdl.taxonomy import Taxonomy
from engine.understand.answers import load_words
from engine.understand.lexicon import Lexicon
from sim import world as world_mod
from sim.simrobot import SimRobot


def _edit_keeping_mtime(path: Path, old: str, new: str) -> None:
    """Replace `old` by `new` (same length) and put the old mtime back: a stat-keyed cache
    would not see this edit."""
    assert len(old) == len(new)
    st = path.stat()
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert path.stat().st_size == st.st_size


def test_shipped_files_are_parsed_once_per_process(monkeypatch: pytest.MonkeyPatch) -> None:
    def load_all() -> None:
        assert Lexicon.load() is Lexicon.load()
        assert Taxonomy.load() is Taxonomy.load()
        assert load_words() is load_words()
        FeatureModel.load()
        UserStore()
        TeachRules.load()
        world_mod.load({"base": "default", "doors": [{"id": "bedroom", "open": False}]})

    load_all()  # whatever this process had not parsed yet
    calls = []
    real = yaml.SafeLoader.__init__

    def counting(self, stream):  # every parse, safe_load's and load_yaml's, builds a SafeLoader
        calls.append(stream)
        real(self, stream)

    monkeypatch.setattr(yaml.SafeLoader, "__init__", counting)
    load_all()
    load_all()
    assert calls == []


def test_an_edited_lexicon_is_read_again_even_with_its_old_mtime(tmp_path: Path) -> None:
    path = tmp_path / "lexicon.yaml"
    shutil.copy(rules_dir() / "lexicon.yaml", path)
    before = Lexicon.load(path)
    assert before.lookup("sofa", ["places"]) is not None or before.lookup("sofa", ["objects"]) is None
    _edit_keeping_mtime(path, "coke:", "cola:")
    after = Lexicon.load(path)
    assert after is not before
    assert "cola" in after.canonicals("objects") and "coke" not in after.canonicals("objects")
    assert "coke" in Lexicon.load().canonicals("objects")  # the shipped file's parse is untouched


def test_an_edited_taxonomy_and_answer_words_are_read_again(tmp_path: Path) -> None:
    tax = tmp_path / "taxonomy.yaml"
    shutil.copy(rules_dir() / "taxonomy.yaml", tax)
    first = Taxonomy.load(tax)
    assert first is Taxonomy.load(tax)
    name = next(iter(first.subtasks))
    data = yaml.safe_load(tax.read_text(encoding="utf-8"))
    data["subtasks"][name]["description"] = "edited"
    tax.write_text(yaml.safe_dump(data), encoding="utf-8")
    assert Taxonomy.load(tax) is not first
    assert "edited" in Taxonomy.load(tax).subtasks[name].description

    answers = tmp_path / "answers.yaml"
    shutil.copy(rules_dir() / "answers.yaml", answers)
    words = load_words(answers)
    assert "righto" not in words.yes_words
    data = yaml.safe_load(answers.read_text(encoding="utf-8"))
    data["affirmative"]["words"] = [*data["affirmative"]["words"], "righto"]
    answers.write_text(yaml.safe_dump(data), encoding="utf-8")
    assert "righto" in load_words(answers).yes_words


def test_an_edited_feature_weight_is_read_again_even_with_its_old_mtime(tmp_path: Path) -> None:
    path = tmp_path / "features.yaml"
    shutil.copy(shipped_cases_dir() / "features.yaml", path)
    weights = FeatureModel.load(path).weights
    _edit_keeping_mtime(path, "    weight: 3\n", "    weight: 7\n")
    edited = FeatureModel.load(path).weights
    assert edited != weights and 7 in edited.values()


def test_every_caller_gets_its_own_copy_of_the_values(tmp_path: Path) -> None:
    path = tmp_path / "users.yaml"
    shutil.copy(rules_dir() / "users.yaml", path)
    first = yamlfile.read_yaml_file(path, what="the users")
    first["users"].clear()
    assert yamlfile.read_yaml_file(path, what="the users")["users"]
    # a world file's data: _resolve pops `base:`, _merge rewrites lists; the next load is as fresh
    fresh = world_mod.load({"base": "default", "doors": [{"id": "bedroom", "open": False}]})
    world_mod.load({"base": "default", "objects": [{"id": "coke_can", "remove": True}]})
    assert world_mod.load({"base": "default", "doors": [{"id": "bedroom", "open": False}]}) == fresh
    assert "coke_can" in {o.id for o in world_mod.load("default").objects}


def test_plain_copy_keeps_aliases_shared_like_a_fresh_parse() -> None:
    data = yaml.safe_load("a: &x [1, {b: 2}]\nc: *x\nd: !!set {e}\n")
    copied = yamlfile.plain_copy(data)
    assert copied == data and copied["a"] is copied["c"] and copied["a"] is not data["a"]
    assert copied["d"] == {"e"} and copied["d"] is not data["d"]


def test_a_broken_file_is_not_remembered(tmp_path: Path) -> None:
    path = tmp_path / "features.yaml"
    path.write_text("features: [\n", encoding="utf-8")
    with pytest.raises(Exception, match="YAML"):
        FeatureModel.load(path)
    shutil.copy(shipped_cases_dir() / "features.yaml", path)
    assert FeatureModel.load(path).weights == FeatureModel.load().weights


# ---- a world reload over a kept renderer ---------------------------------------------------

FIRST = ({"base": "default", "people": {"son": {"room": "kitchen", "position": [6.5, 1.5]}}},
         [{"kind": "stuck_door", "door": "bedroom"}])
SECOND = ({"base": "default", "doors": [{"id": "kitchen", "open": False}],
           "people": {"father": {"room": "bedroom", "position": [2.9, 6.5], "yaw": -90}}},
          [{"kind": "missing_object", "object": "cup"}, {"kind": "stuck_door", "door": "kitchen"}])


def _state(robot: SimRobot) -> dict:
    def grab() -> dict:
        sim = robot.sim
        m, d = sim.model, sim.data
        return {
            "qpos": d.qpos.copy(), "qvel": d.qvel.copy(), "ctrl": d.ctrl.copy(), "time": d.time,
            "mocap": d.mocap_pos.copy(), "eq_active": d.eq_active.copy(), "eq_data": m.eq_data.copy(),
            "contype": m.geom_contype.copy(), "rgba": m.geom_rgba.copy(),
            "gravcomp": m.body_gravcomp.copy(), "friction": m.geom_friction.copy(),
            "belief": (dict(sim.belief.room), {k: v.copy() for k, v in sim.belief.seen_at.items()}),
            "missing": set(sim.missing), "people": (dict(sim.people.handed), sim.people.follower),
        }
    state = robot._call(grab)
    state["facts"] = robot.world_facts()
    state["overview"] = robot.snapshot(None, "overview")
    state["robot"] = robot.snapshot(None, "robot")
    return state


def _same(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for key in a:
        if key == "belief":
            assert a[key][0] == b[key][0], key
            assert a[key][1].keys() == b[key][1].keys(), key
            assert all(np.array_equal(a[key][1][k], b[key][1][k]) for k in a[key][1]), key
        elif isinstance(a[key], np.ndarray):
            assert np.array_equal(a[key], b[key]), key
        else:
            assert a[key] == b[key], key


def test_a_reload_over_the_kept_renderer_gives_a_fresh_loads_state() -> None:
    with SimRobot(*FIRST[:1], faults=FIRST[1]) as reused, SimRobot(None) as fresh:
        renderer = reused._renderer
        kept = (renderer._gl, renderer._context, renderer._scene)
        reused._call(lambda: reused.sim.settle(0.5))  # the first world moved on
        reused.snapshot(None, "robot")
        reused.load_world(*SECOND)
        assert reused._renderer is renderer  # the GL context, and here its MjrContext and scene too
        assert (renderer._gl, renderer._context, renderer._scene) == kept
        fresh.load_world(*SECOND)
        _same(_state(reused), _state(fresh))
        assert not _state(reused)["facts"].doors[[d.id for d in _state(reused)["facts"].doors]
                                                 .index("kitchen")].open


def test_the_renderer_draws_what_mujocos_own_renderer_draws() -> None:
    import mujoco

    with SimRobot(*SECOND[:1], faults=SECOND[1]) as robot:
        robot.load_world(*FIRST)  # rebound once
        ours = {cam: robot.snapshot(None, cam) for cam in ("overview", "robot")}

        def reference() -> dict:
            ref = mujoco.Renderer(robot.sim.model, height=240, width=320)
            try:
                ref.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
                ref.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
                out = {}
                for view, cam in (("overview", "overview"), ("robot", "head_cam")):
                    ref.update_scene(robot.sim.data, cam)
                    out[view] = ref.render().copy()
                return out
            finally:
                ref.close()

        theirs = robot._call(reference)
        assert all(np.array_equal(ours[c], theirs[c]) for c in ours)

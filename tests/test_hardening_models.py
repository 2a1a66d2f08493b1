"""Issue 27 item 7: a case base's own features.yaml and preferences.yaml are read only when
regular files inside it, and every problem with them is said, never passed over: a link out
of the case base, a FIFO or a directory in their place, an unknown or misspelt key (with the
key meant), a value YAML reads as no text."""
from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from test_hardening_support import REPO

from engine.errors import IdroError
from engine.retrieve.features import FEATURE_KEYS, FeatureModel
from engine.reuse.users import UserStore

SHIPPED = (REPO / "cases" / "features.yaml").read_text(encoding="utf-8")


@pytest.mark.parametrize("plant", ["symlink", "fifo", "directory", "dev-zero"])
def test_a_features_yaml_that_is_no_regular_file_is_refused_not_ignored(
        case_dir: Path, tmp_path: Path, plant: str) -> None:
    own = case_dir / "features.yaml"
    own.unlink()  # the copy of the shipped model
    outside = tmp_path / "elsewhere.yaml"
    outside.write_text(SHIPPED, encoding="utf-8")
    {"symlink": lambda: own.symlink_to(outside), "fifo": lambda: os.mkfifo(own),
     "directory": lambda: own.mkdir(), "dev-zero": lambda: own.symlink_to("/dev/zero")}[plant]()
    with pytest.raises(IdroError, match="the feature model is (a symbolic link|a FIFO|a directory)") as err:
        FeatureModel.load(case_dir)
    assert str(own) in str(err.value) and "\n" not in str(err.value)


def test_a_case_base_without_its_own_model_uses_the_shipped_one(case_dir: Path) -> None:
    (case_dir / "features.yaml").unlink(missing_ok=True)
    assert FeatureModel.load(case_dir).where.endswith("cases/features.yaml")


def _with(case_dir: Path, old: str, new: str) -> Path:
    assert old in SHIPPED
    (case_dir / "features.yaml").write_text(SHIPPED.replace(old, new, 1), encoding="utf-8")
    return case_dir


@given(st.sampled_from(FEATURE_KEYS), st.integers(0, 100))
@example("weight", 1)  # wieght: the issue's
@settings(max_examples=25, deadline=None)
def test_a_misspelt_feature_key_is_refused_with_the_key_meant(key: str, at: int) -> None:
    at %= len(key) - 1
    typo = key[:at] + key[at + 1] + key[at] + key[at + 2:]  # two letters swapped
    if typo == key:
        return
    text = SHIPPED.replace("    weight: 3\n", f"    weight: 3\n    {typo}: 1\n", 1)
    path = Path(os.environ.get("TMPDIR", "/tmp")) / f"idro-typo-{os.getpid()}.yaml"
    path.write_text(text, encoding="utf-8")
    try:
        with pytest.raises(IdroError, match=f"unknown key '{typo}'; did you mean '{key}'"):
            FeatureModel.load(path)
    finally:
        path.unlink()


def test_many_unknown_keys_are_refused_at_once(case_dir: Path) -> None:
    extra = "".join(f"k{i}: {i}\n" for i in range(200))
    (case_dir / "features.yaml").write_text(SHIPPED + extra, encoding="utf-8")
    with pytest.raises(IdroError, match=r"unknown key 'k0' \(and 199 more unknown keys\)"):
        FeatureModel.load(case_dir)


def test_a_feature_model_of_many_thousand_keys_is_refused_before_its_values_are_built(case_dir: Path) -> None:
    extra = "".join(f"k{i}: {i}\n" for i in range(6_000))
    (case_dir / "features.yaml").write_text(SHIPPED + extra, encoding="utf-8")
    with pytest.raises(IdroError, match=r"the feature model has over 10000 entries"):
        FeatureModel.load(case_dir)


@pytest.mark.parametrize("value,kind", [(".nan", "float"), ("true", "bool"), ("3", "int")])
def test_a_learned_preference_yaml_reads_as_no_text_is_refused(tmp_path: Path, value: str, kind: str) -> None:
    path = tmp_path / "preferences.yaml"
    path.write_text(f"preferences:\n  son:\n    accept-state:coke:glass: {value}\n", encoding="utf-8")
    with pytest.raises(IdroError, match=f"must be text.*as a {kind}.*put it in quotes"):
        UserStore(learned_path=path)


def test_a_preferences_yaml_that_links_out_of_the_case_base_is_refused(case_dir: Path,
                                                                       tmp_path: Path) -> None:
    outside = tmp_path / "secret.yaml"
    outside.write_text("preferences:\n  son:\n    k: v\n", encoding="utf-8")
    (case_dir / "preferences.yaml").symlink_to(outside)
    with pytest.raises(IdroError, match="is a symbolic link"):
        UserStore(learned_path=case_dir / "preferences.yaml")


@pytest.mark.parametrize("option,value", [("--user", "nosuch"), ("--noise", "nan"), ("--time", "7"),
                                          ("--location", "attic")])
def test_retrieve_refuses_a_context_value_it_would_compare_as_typed(
        case_dir: Path, capsys: pytest.CaptureFixture[str], option: str, value: str) -> None:
    from idro_tui.cli import main

    assert main(["retrieve", "Bring me a coke", option, value, "--cases", str(case_dir)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{option} '{value}'" in err

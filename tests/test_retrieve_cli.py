"""`idro retrieve`: Fig. 4's tables, one JSON object, exit 2 on a command it cannot understand."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from idro_tui.cli import main

REPO = Path(__file__).resolve().parent.parent


def test_json_prints_one_object_with_the_understood_query_and_ranked_results(case_dir, capsys):
    rc = main(["retrieve", "Bring me a coke", "--time", "12:00 AM", "--json", "--k", "3",
               "--cases", str(case_dir)])
    out = capsys.readouterr().out
    assert rc == 0 and out.count("\n") == 1
    doc = json.loads(out)
    assert doc["query"] == {"Location": "bedroom", "Identity": "father", "Time": "00:00",
                            "TaskCategory": "Carrying", "Target": "kitchen", "Object": "coke",
                            "State": "", "Noise": "calm"}  # Target from the world, as a run
    results = doc["results"]
    assert len(results) == 3 and results[0]["case_id"] == "bring-glass-of-coke"
    assert [r["distance"] for r in results] == sorted(r["distance"] for r in results)
    time = results[0]["features"]["Time"]
    assert set(time) == {"query", "case", "weight", "distance", "contribution"}
    assert (time["query"], time["case"], time["weight"]) == ("00:00", "01:00", 3.0)


@pytest.mark.sim
@pytest.mark.parametrize("text,user,location,when", [
    ("bring me the cup", "son", "living_room", "14:00"),
    ("Bring me a coke", "father", "bedroom", "01:00"),
    ("close the kitchen door", "grandmother", "kitchen", "22:30"),
])
def test_idro_retrieve_and_idro_run_agree_on_the_case_and_distance(tmp_path, case_dir, capsys, text, user,
                                                                   location, when):
    import yaml

    rc = main(["retrieve", text, "--user", user, "--location", location, "--time", when, "--json",
               "--k", "1", "--cases", str(case_dir)])
    best = json.loads(capsys.readouterr().out)["results"][0]
    scenario = tmp_path / "s.yaml"
    scenario.write_text(yaml.safe_dump({"user": user, "context": {"location": location, "time": when},
                                        "turns": [{"say": text}]}))
    proc = subprocess.run([sys.executable, "-m", "idro_tui.cli", "run", str(scenario), "--json", "--cases",
                           str(case_dir)], capture_output=True, text=True, timeout=240, cwd=REPO)
    retrieved = next(json.loads(line) for line in proc.stdout.splitlines()
                     if json.loads(line)["event"] == "retrieved")
    assert rc == 0 and (retrieved["case_id"], retrieved["distance"]) == (best["case_id"],
                                                                         round(best["distance"], 4))


def test_table_shows_every_feature_side_by_side_with_its_contribution(case_dir, capsys):
    rc = main(["--cases", str(case_dir), "--user", "father", "retrieve", "get me a glass of cola",
               "--time", "01:00", "--k", "1"])
    out = capsys.readouterr().out
    assert rc == 0
    for word in ("feature", "weight", "query", "case", "local distance", "contribution",
                 "Location", "TaskCategory", "Noise", "bring-glass-of-coke", "distance 0.0000"):
        assert word in out


def test_typo_note_is_shown(case_dir, capsys):
    assert main(["retrieve", "brnig me a coke", "--time", "00:00", "--json", "--cases", str(case_dir)]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert "'brnig' read as 'bring'" in doc["notes"]


def test_user_location_and_noise_options_reach_the_query(case_dir, capsys):
    main(["retrieve", "bring me a book", "--user", "grandma", "--location", "lounge", "--noise", "noisy",
          "--time", "15:00", "--json", "--cases", str(case_dir)])
    q = json.loads(capsys.readouterr().out)["query"]
    assert (q["Identity"], q["Location"], q["Noise"], q["Object"]) == (
        "grandmother", "living_room", "noisy", "book")


def test_a_command_it_cannot_understand_exits_2_with_one_line(case_dir):
    proc = subprocess.run([sys.executable, "-m", "idro_tui.cli", "retrieve", "sing me a song", "--cases",
                           str(case_dir)], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert "no known task verb" in proc.stderr


def test_a_bad_time_exits_2_naming_the_option(case_dir, capsys):
    assert main(["retrieve", "bring me a coke", "--time", "25:99", "--cases", str(case_dir)]) == 2
    assert "--time '25:99'" in capsys.readouterr().err


def test_default_case_base_is_the_users_seeded_copy(capsys, tmp_path):
    assert main(["retrieve", "bring me a coke", "--time", "00:00", "--json", "--k", "1"]) == 0
    assert json.loads(capsys.readouterr().out)["results"][0]["case_id"] == "bring-glass-of-coke"
    assert (tmp_path / "xdg" / "idro" / "cases" / "bring-glass-of-coke.xml").is_file()


@pytest.mark.parametrize("option, says", [("--user", "unknown user 'nobody'"),
                                          ("--world", "unknown world 'nowhere'")])
def test_the_app_with_an_unknown_user_or_world_exits_2_before_the_ui(option, says, capsys):
    """Not an app answering "starting the engine…" forever: one line, exit 2, no UI."""
    rc = main([option, {"--user": "nobody", "--world": "nowhere"}[option]])
    err = capsys.readouterr().err
    assert rc == 2 and err.startswith(f"idro: {says}") and err.count("\n") == 1

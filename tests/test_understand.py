"""Understanding commands: text + context -> Query (engine/understand/command.py, rules/lexicon.yaml)."""
from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.errors import IdroError
from engine.understand.command import understand
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query

CTX = Context(user="father", location="bedroom", time="00:00")


@pytest.mark.parametrize(
    ("text", "category", "obj", "state", "target", "destination", "person"),
    [
        ("Bring me a coke", "Carrying", "coke", "", "", "", ""),
        ("could you fetch me a cola please", "Carrying", "coke", "", "", "", ""),
        ("get me a glass of coke", "Carrying", "coke", "glass", "", "", ""),
        ("brnig me a coke", "Carrying", "coke", "", "", "", ""),
        ("throw this can into the wastebasket", "Throwing", "can", "can", "", "wastebasket", ""),
        ("vacuum the living room", "Vacuuming", "", "", "living_room", "", ""),
        ("guide the guest to the kitchen", "Guiding", "", "", "kitchen", "kitchen", "guest"),
        ("open the bedroom door", "OpeningDoor", "door", "", "bedroom", "door:bedroom", ""),
    ],
)
def test_example_commands_map_to_category_object_and_places(text, category, obj, state, target,
                                                            destination, person):
    q = understand(text, CTX)
    assert (q.task_category, q.obj, q.state, q.target, q.destination, q.person) == (
        category, obj, state, target, destination, person)
    assert q.context == CTX
    assert q.features()["Location"] == "bedroom"


def test_word_order_and_politeness_do_not_matter():
    q = understand("please, a coke, bring it", CTX)
    assert (q.task_category, q.obj) == ("Carrying", "coke")
    q = understand("Can you bring me a Coca-Cola?", CTX)
    assert (q.task_category, q.obj) == ("Carrying", "coke")


def test_typo_is_read_as_the_nearest_word_and_noted():
    q = understand("brnig me a coke", CTX)
    assert "'brnig' read as 'bring'" in q.notes


def test_word_too_far_from_any_known_word_is_not_guessed():
    with pytest.raises(IdroError, match="no known task verb"):
        understand("xylophone me a coke", CTX)


def test_synonyms_map_to_canonical_values():
    q = understand("take the visitor to the lounge", CTX)
    assert (q.task_category, q.person, q.target) == ("Guiding", "guest", "living_room")
    q = understand("put the tin in the dustbin", CTX)
    assert (q.task_category, q.obj, q.destination) == ("Throwing", "can", "wastebasket")


def test_source_room_is_the_carrying_target():
    q = understand("bring me a coke from the kitchen", CTX)
    assert (q.target, q.destination) == ("kitchen", "")


def test_deictic_command_has_no_object_and_a_note():
    q = understand("bring me that", CTX)
    assert q.task_category == "Carrying" and q.obj == ""
    assert any("no object named" in n for n in q.notes)


def test_unknown_object_is_kept_as_said_and_noted():
    q = understand("bring me a sandwich", CTX)
    assert q.obj == "sandwich"
    assert any("not a known object" in n for n in q.notes)


def test_command_without_a_known_verb_names_the_input_and_the_known_tasks():
    with pytest.raises(IdroError) as exc:
        understand("sing me a song", CTX)
    msg = str(exc.value)
    assert "'sing me a song'" in msg and "Carrying" in msg and "\n" not in msg


def test_verb_needing_an_object_without_one_names_what_is_missing():
    with pytest.raises(IdroError, match="names nothing to bring: say which object"):
        understand("bring me", CTX)


def test_empty_command_is_refused_clearly():
    with pytest.raises(IdroError, match="empty command"):
        understand("   \x00\u200f ", CTX)


def test_huge_input_is_cut_and_still_understood():
    q = understand("bring me a coke " + "x" * 100_000, CTX)
    assert (q.task_category, q.obj) == ("Carrying", "coke")
    assert any("cut to its first" in n for n in q.notes)
    assert len(q.text) <= Lexicon.load().max_command_chars


def test_control_characters_and_rtl_text_do_not_crash():
    q = understand("bri\x00ng\x1b[31m me a \u202ecoke\u202c", CTX)
    assert q.task_category in ("Carrying",) and "\x00" not in q.text and "\x1b" not in q.text
    with pytest.raises(IdroError, match="no known task verb"):
        understand("\u05d4\u05d1\u05d0 \u05dc\u05d9 \u05e7\u05d5\u05dc\u05d4", CTX)


def test_a_lexicon_edit_changes_understanding(tmp_path):
    src = Lexicon.load().where
    text = open(src, encoding="utf-8").read().replace("  coke: [cola,", "  coke: [fizzy pop, cola,")
    path = tmp_path / "lexicon.yaml"
    path.write_text(text, encoding="utf-8")
    q = understand("bring me a fizzy pop", CTX, Lexicon.load(path))
    assert q.obj == "coke"


def test_broken_lexicon_is_reported_with_file_and_line(tmp_path):
    path = tmp_path / "lexicon.yaml"
    path.write_text("tasks:\n  Carrying: [bring\n", encoding="utf-8")
    with pytest.raises(IdroError, match=r"lexicon\.yaml:\d+"):
        Lexicon.load(path)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=300))
def test_any_text_gives_a_query_or_an_idro_error(text):
    try:
        q = understand(text, CTX)
    except IdroError as exc:
        assert str(exc) and "\n" not in str(exc)
        return
    assert isinstance(q, Query) and q.task_category in Lexicon.load().tasks


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(["bring", "me", "a", "coke", "please", "the", "kitchen", "glass", "of",
                                 "to", "guest", "throw", "can", "bin", "that", "open", "door", "cola",
                                 "vacuum", "lounge", "\u202e", "\x00", "brnig"]), max_size=12))
def test_any_mix_of_known_words_gives_a_query_or_an_idro_error(words):
    try:
        understand(" ".join(words), CTX)
    except IdroError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(["bring me", "Could you get", "I'd like", "fetch", "throw", "bring grandma"]),
       st.lists(st.sampled_from(["a coke", "the cup", "the book", "a glass of coke", "coke in a glass",
                                 "some water", "the can", "a bottle of water"]), min_size=2, max_size=4),
       st.lists(st.sampled_from([" and ", ", ", " and also ", ", and "]), min_size=3, max_size=3),
       st.sampled_from(["", " please", " to grandma", " from the kitchen", " away"]))
def test_two_things_split_into_commands_of_one_thing_each(verb, things, joiners, tail):
    from engine.understand.command import conjunction

    text = verb + " " + things[0] + "".join(j + t for j, t in zip(joiners, things[1:], strict=False)) + tail
    split = conjunction(text)
    assert split is not None and len(split.parts) == len(things), text
    whole = understand(text, CTX)
    for part, thing, kind in zip(split.parts, things, split.kinds, strict=True):
        alone = understand(f"{verb} {thing}{tail}", CTX)
        q = understand(part, CTX)
        assert (q.task_category, q.obj, q.state, q.person) == (
            whole.task_category, alone.obj, alone.state, alone.person) and kind == alone.obj, part
        assert not any("things named" in n for n in q.notes)


def test_a_pronoun_list_that_is_not_a_list_is_a_one_line_error(tmp_path):
    src = Lexicon.load().where
    text = open(src, encoding="utf-8").read().replace("  them: []", "  them: everybody")
    path = tmp_path / "lexicon.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(IdroError, match="pronouns.them must be a list") as exc:
        Lexicon.load(path)
    assert "\n" not in str(exc.value)


# ---- negated commands: read, noted, and not to be carried out --------------------------------

from engine.understand.command import conjunction, negation  # noqa: E402

NEGATORS = ["do not", "don't", "please don't", "never", "no need to", "you don't have to",
            "please do not", "i don't want you to", "there is no need to"]
TASKS = [("vacuum the kitchen", "Vacuuming", "vacuum the kitchen"),
         ("bring me the coke", "Carrying", "bring you the coke"),
         ("throw the can away", "Throwing", "throw the can away"),
         ("open the bedroom door", "OpeningDoor", "open the bedroom door"),
         ("guide the guest to the kitchen", "Guiding", "guide the guest to the kitchen")]


@pytest.mark.parametrize("negator", NEGATORS)
@pytest.mark.parametrize(("task", "category", "said"), TASKS)
def test_a_negated_task_verb_is_read_noted_and_not_to_be_done(negator, task, category, said):
    text = f"{negator} {task}"
    denied = negation(text)
    assert denied is not None, text
    assert denied.reply() == f"All right, I will not {said}."
    q = understand(text, CTX)
    assert q.task_category == category
    assert any("not carried out" in n for n in q.notes), q.notes
    assert conjunction(text) is None


@pytest.mark.parametrize("text", ["stop vacuuming the kitchen", "stop bringing me coke",
                                  "can you not vacuum the kitchen please", "dont brnig me the coke",
                                  "don't bring me a coke and a cup"])
def test_other_negations_of_the_task_verb(text):
    assert negation(text) is not None


@pytest.mark.parametrize(("text", "category", "obj"), [
    ("don't forget to bring the coke", "Carrying", "coke"),
    ("do not forget to vacuum the kitchen", "Vacuuming", ""),
    ("why not bring me a coke", "Carrying", "coke"),
    ("Bring me a coke", "Carrying", "coke"),
    ("vacuum the kitchen, not the bedroom", "Vacuuming", ""),
])
def test_phrases_that_only_look_negated_are_carried_out(text, category, obj):
    assert negation(text) is None
    q = understand(text, CTX)
    assert (q.task_category, q.obj) == (category, obj)


@pytest.mark.parametrize(("text", "category", "obj", "target"), [
    ("I don't want the can, bring me a glass", "Carrying", "glass", ""),
    ("bring me a coke, not a glass", "Carrying", "coke", ""),
    ("don't vacuum the kitchen, vacuum the bedroom", "Vacuuming", "", "bedroom"),
    ("bring me a coke and don't open the door", "Carrying", "coke", ""),
])
def test_a_negated_clause_beside_a_task_is_left_out_with_a_note(text, category, obj, target):
    assert negation(text) is None
    q = understand(text, CTX)
    assert (q.task_category, q.obj, q.target) == (category, obj, target)
    assert any("left out" in n for n in q.notes), q.notes
    assert q.state != "glass" or obj == "glass"  # "not a glass" names no state
    assert conjunction(text) is None  # "a coke, not a glass" is one thing

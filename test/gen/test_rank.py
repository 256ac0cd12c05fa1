"""Coverage, the search's second ranking key: named actions, the description's values, and the
structure its words ask for."""
from treewright.bt.palette import Palette
from treewright.gen.rank import coverage



def _cov(desc, tree):
    return coverage(desc, Palette("4"), tree)


def test_actions_and_values_named_in_the_description():
    desc = 'Go to (2, 1), then press "Button Q". The available actions are: "moveTo", "PressButton", "Dock"'
    full = '<root><Sequence><MoveTo x="2" y="1"/><PressButton label="Button Q"/><Dock/></Sequence></root>'
    part = '<root><Sequence><MoveTo x="2" y="1"/></Sequence></root>'
    a, b = _cov(desc, full), _cov(desc, part)
    assert a.score == 1.0 and not a.actions_missing and not a.values_missing
    assert b.actions_missing == ["PressButton", "Dock"] and b.values_missing == ["Button Q"]
    assert b.score < a.score


def test_structure_cues():
    desc = "Grasp the cup, up to five attempts; repeat the inspection 3 times; wait until the door is open; otherwise dock."
    good = ('<root><Fallback><Sequence><RetryUntilSuccessful num_attempts="5"><Grasp/></RetryUntilSuccessful>'
            '<Repeat num_cycles="3"><Inspect/></Repeat></Sequence><Dock/></Fallback></root>')
    bad = '<root><Sequence><RetryUntilSuccessful num_attempts="12"><Grasp/></RetryUntilSuccessful><Inspect/></Sequence></root>'
    g, b = _cov(desc, good), _cov(desc, bad)
    assert g.cues_missing == [] and len(g.cues) == 4
    assert set(b.cues_missing) == {"RetryUntilSuccessful num_attempts=5", "Repeat num_cycles=3",
                                   "an alternative for 'otherwise/on failure'"}
    assert g.score > b.score


def test_a_number_inside_a_quoted_value_is_part_of_that_value():
    desc = 'Pick up parcel "P-17" in the "mail room" and bring it to "office 204", then wait 3 seconds.'
    tree = '<root><Sequence><Pick item="P-17" at="mail room"/><GoTo to="office 204"/><Sleep msec="3000"/></Sequence></root>'
    c = _cov(desc, tree)
    assert c.values == ["3", "P-17", "mail room", "office 204"]  # no 17 or 204 of their own
    assert c.values_missing == ["3"]  # 3 seconds is written 3000 ms: still counted missing, as written


def test_named_nodes_are_spelled_as_the_palette_spells_them(tmp_path):
    from treewright.gen.rank import named_nodes

    f = tmp_path / "p.xml"
    f.write_text('<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"/><Action ID="EmptyTray"/>'
                 '<Condition ID="IsFree"/></TreeNodesModel></root>')
    pal = Palette.from_files([f])
    desc = 'Go somewhere, empty the tray. The available actions are: "moveTo", "emptyTray", "Teleport"'
    assert named_nodes(desc, pal) == ["MoveTo", "EmptyTray"]  # Teleport is in no palette: no tree can hold it


def test_an_alternative_needs_two_children_and_until_needs_its_condition(tmp_path):
    from treewright.bt.palette import resolve

    f = tmp_path / "p.xml"
    f.write_text('<root BTCPP_format="4"><TreeNodesModel><Condition ID="DoorOpen"/><Action ID="Push"/>'
                 '<Action ID="Dock"/></TreeNodesModel></root>')
    pal = resolve([str(f)])[0]
    desc = "Push until the door is open; otherwise dock."
    good = ('<root BTCPP_format="4"><BehaviorTree ID="M"><Fallback><RetryUntilSuccessful num_attempts="-1">'
            '<Sequence><Push/><DoorOpen/></Sequence></RetryUntilSuccessful><Dock/></Fallback></BehaviorTree></root>')
    # a Fallback with one child, a loop that never checks the door
    hollow = ('<root BTCPP_format="4"><BehaviorTree ID="M"><Fallback><RetryUntilSuccessful num_attempts="-1">'
              '<Sequence><Push/><Dock/></Sequence></RetryUntilSuccessful></Fallback></BehaviorTree></root>')
    assert coverage(desc, pal, good).cues_missing == []
    assert set(coverage(desc, pal, hollow).cues_missing) == {"a loop for 'until'",
                                                             "an alternative for 'otherwise/on failure'"}
    # text that does not parse (a candidate cut off) is judged by its tags, as before
    assert coverage(desc, pal, hollow[:-30]).cues_missing == []


def test_more_phrasings_ask_for_an_alternative_or_a_repeat():
    alt = "an alternative for 'otherwise/on failure'"
    flat = '<root><Sequence><Lift/><Swing/><Lower/></Sequence></root>'
    for desc in ("Lift the box; else wave.", "Lift and swing; should the lift or the swing fail, lower it.",
                 "Lift it. If anything goes wrong, lower it.", "Lift it. On error, lower it.",
                 "// lift or swing fails -> lower"):
        assert alt in _cov(desc, flat).cues_missing, desc
    assert "Repeat num_cycles=3" in _cov("Do 3 rounds of grooming.", flat).cues_missing
    assert "Repeat num_cycles=4" in _cov("Drill a hole. Do this 4 times.", flat).cues_missing
    assert _cov("Lift the box 4 meters.", flat).cues == []  # a measure is no cue

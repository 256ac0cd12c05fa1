"""The rule-based draft (gen/draft.py): each clause of part 3 gives its idiom's tree, values go to the ports
their words and types name, and every draft is valid on its palette. The descriptions and palettes here are
written for these tests (none of the eval sets)."""
import xml.etree.ElementTree as ET

import pytest

from treewright.bt.palette import Palette
from treewright.bt import palette as BP
from treewright.check import check_text
from treewright.gen.compose import composed_examples
from treewright.gen.draft import draft, stem, tokens
from treewright.gen.rank import coverage

KITCHEN = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToCounter"><input_port name="counter" type="std::string"/></Action>
  <Action ID="GraspCup"><input_port name="cup" type="std::string"/></Action>
  <Action ID="PourCoffee"><input_port name="ml" type="int"/><input_port name="blend" type="std::string"/></Action>
  <Action ID="HandOver"><input_port name="guest" type="std::string"/></Action>
  <Condition ID="CupIsEmpty"/>
  <Condition ID="GuestIsWaiting"><input_port name="guest" type="std::string"/></Condition>
  <Action ID="SayText"><input_port name="text" type="std::string"/></Action>
  <Action ID="ParkArm"/>
</TreeNodesModel></root>"""

ROVER = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="TakeSoilSample"><input_port name="depth_cm" type="int"/></Action>
  <Action ID="SendReport"><input_port name="station" type="std::string"/></Action>
  <Condition ID="BatteryAbove"><input_port name="percent" type="double"/></Condition>
  <Action ID="ReturnToLander"/>
</TreeNodesModel></root>"""


def _pal(tmp_path, text, name="p.xml"):
    f = tmp_path / name
    f.write_text(text)
    return Palette("4").with_models(list(BP.resolve([str(f)])[0].user.values()))


def _tree(xml: str) -> ET.Element:
    root = ET.fromstring(xml)
    return root.find("BehaviorTree")[0]


def _shape(el: ET.Element) -> str:
    """The tree as one line: Tag(attr=v)[children]."""
    a = ",".join(f"{k}={v}" for k, v in el.attrib.items())
    kids = "".join(_shape(c) for c in el)
    return el.tag + (f"({a})" if a else "") + (f"[{kids}]" if kids else "") + " "


@pytest.fixture
def kitchen(tmp_path):
    return _pal(tmp_path, KITCHEN, "kitchen.xml")


@pytest.fixture
def rover(tmp_path):
    return _pal(tmp_path, ROVER, "rover.xml")


def _drafted(description, pal) -> str:
    """The draft's tree as one line (_shape), after checking that it is valid on the palette."""
    x = draft(description, pal)
    _valid(x, pal)
    return _shape(_tree(x))


def _valid(xml, pal):
    _, diags = check_text(xml, pal)
    errs = [d for d in diags if int(d.severity) == 1]
    assert not errs, [d.message for d in errs]


def test_words_forms_and_ids():
    assert stem("pours") == stem("pouring") == stem("poured") == stem("Pour")
    assert stem("passes") == stem("pass") and stem("dropped") == stem("drop")
    kinds = [(t.kind, t.text) for t in tokens('Go to (2, -1.5), pick "red cup" 3 times')]
    assert ("tuple", "(2, -1.5)") in kinds and ("quoted", "red cup") in kinds and ("number", "3") in kinds


def test_up_to_n_attempts_retries_the_step_before_it_and_recovery_takes_the_job(rover):
    x = draft("Drive to (3, 3), take a soil sample 10 cm deep, trying up to 4 times, and send the report to "
              '"base-1". In case of failure, return to the lander.', rover)
    _valid(x, rover)
    t = _tree(x)
    assert t.tag == "Fallback" and t[1].tag == "ReturnToLander"
    assert _shape(t[0]) == ("Sequence[DriveTo(x=3,y=3) RetryUntilSuccessful(num_attempts=4)[TakeSoilSample(depth_cm=10) ] "
                            "SendReport(station=base-1) ] ")


def test_a_leading_count_repeats_the_rest_of_the_sentence(kitchen):
    x = draft('Five times: grasp cup "c1", then pour 60 ml. Actions: "GraspCup", "PourCoffee"', kitchen)
    assert _shape(_tree(x)) == "Repeat(num_cycles=5)[Sequence[GraspCup(cup=c1) PourCoffee(ml=60) ] ] "


def test_if_without_otherwise_skips_the_step_when_the_condition_fails(kitchen):
    x = draft('Grasp cup "c9". If the cup is empty, pour 120 ml. Use "GraspCup", "CupIsEmpty", "PourCoffee".', kitchen)
    _valid(x, kitchen)
    t = _tree(x)
    assert _shape(t) == "Sequence[GraspCup(cup=c9) Fallback[Inverter[CupIsEmpty ] PourCoffee(ml=120) ] ] "


def test_before_each_move_puts_the_guard_and_its_alternative_before_every_move(rover):
    x = draft("Drive to (1, 1) and then to (4, 0). Before each move, check that the battery is above 30 percent, "
              'otherwise return to the lander. Use "DriveTo", "BatteryAbove", "ReturnToLander".', rover)
    _valid(x, rover)
    guard = "Fallback[BatteryAbove(percent=30) ReturnToLander ] "
    assert _shape(_tree(x)) == f"Sequence[{guard}DriveTo(x=1,y=1) {guard}DriveTo(x=4,y=0) ] "


def test_no_draft_when_the_words_name_no_node(kitchen):
    assert draft("Sing a song about the weather.", kitchen) is None
    assert draft("", kitchen) is None and draft("Go to counter A", None) is None


def test_drafts_of_composed_jobs_are_valid(tmp_path):
    """Over the data engine's composed jobs (random palettes; their phrasings often name a node by other words
    than its ID's, "plug in" for Connect, which only the model learns): every draft is valid on its palette,
    nearly every job gets one, and a good share of them use each named action and value and follow each cue."""
    exs = composed_examples(60, seed=4242)
    full = none = 0
    for i, ex in enumerate(exs):
        pal = _pal(tmp_path, ex["palette"], f"c{i}.xml")
        x = draft(ex["description"], pal)
        if x is None:
            none += 1
            continue
        _valid(x, pal)
        cov = coverage(ex["description"], pal, x)
        full += not (cov.actions_missing or cov.values_missing or cov.cues_missing)
    assert none <= 3 and full >= 15, (none, full)


def test_an_overlong_description_gets_no_draft(kitchen):
    from treewright.gen import draft as D

    step = 'Grasp cup "c1" and pour 90 ml. '
    assert draft(step * 3, kitchen) is not None
    assert draft(step * (D.MAX_CHARS // len(step) + 1), kitchen) is None


SORTER = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="GrabParcel"/>
  <Condition ID="IsFragile"/>
  <Condition ID="IsHeavy"/>
  <Action ID="PushToChute"><input_port name="chute" type="std::string"/></Action>
  <Action ID="PhotographParcel"><input_port name="exposure_s" type="double"/><input_port name="lens" type="std::string"/></Action>
  <Action ID="StopBelt"/>
</TreeNodesModel></root>"""


def test_after_each_adds_to_every_stop(rover):
    x = draft('At each of the points (1, 2) and (3, 4), drive there and take a soil sample 5 cm deep. After each sample, '
              'send the report to "hub". Use "DriveTo", "TakeSoilSample", "SendReport".', rover)
    _valid(x, rover)
    stop = "DriveTo(x={},y={}) TakeSoilSample(depth_cm=5) SendReport(station=hub) "
    assert _shape(_tree(x)) == "Sequence[" + stop.format(1, 2) + stop.format(3, 4) + "] "


def test_a_choice_after_an_at_each_sentence_is_still_at_each_stop_until_finally(rover):
    d = ('At each of the points (1, 2) and (3, 4) the rover drives there. If the battery is above 20 percent, it takes a '
         'soil sample 5 cm deep; otherwise it sends the report to "hub". Finally it returns to the lander. '
         'Use "DriveTo", "BatteryAbove", "TakeSoilSample", "SendReport", "ReturnToLander".')
    stop = ("DriveTo(x={},y={}) IfThenElse[BatteryAbove(percent=20) TakeSoilSample(depth_cm=5) "
            "SendReport(station=hub) ] ")
    assert _drafted(d, rover) == "Sequence[" + stop.format(1, 2) + stop.format(3, 4) + "ReturnToLander ] "


#: (what it shows, palette, description, the draft as one line)
ORCHARD = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToTree"><input_port name="tree" type="int"/></Action>
  <Action ID="MoveToGate"><input_port name="gate" type="std::string"/></Action>
  <Action ID="PickFruit"/>
  <Condition ID="BinIsFull"/>
  <Action ID="SwapBin"/>
  <Action ID="SprayTree"><input_port name="ml" type="double"/></Action>
  <Condition ID="LeavesAreWet"/>
  <Action ID="RingBell"/>
  <Action ID="StopMotor"/>
</TreeNodesModel></root>"""

LAB = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PickUpTip"><input_port name="rack" type="std::string"/></Action>
  <Action ID="Aspirate"><input_port name="well" type="std::string"/><input_port name="volume_ul" type="double"/></Action>
  <Action ID="Dispense"><input_port name="well" type="std::string"/><input_port name="volume_ul" type="double"/></Action>
  <Action ID="MixWell"><input_port name="well" type="std::string"/><input_port name="cycles" type="int"/></Action>
  <Action ID="EjectTip"/>
  <Action ID="AdvanceCarriage"><input_port name="length_mm" type="double"/></Action>
  <Condition ID="CarriageAtEnd"/>
  <Condition ID="TipIsSeated"><input_port name="min_force" type="double"/></Condition>
  <Action ID="CheckPressure"/>
  <Action ID="RecordFault"><input_port name="label" type="std::string"/></Action>
  <Action ID="ShakePlate"><input_port name="fast" type="bool"/></Action>
</TreeNodesModel></root>"""

YARD = """<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="GateIsOpen"><input_port name="gate" type="std::string"/></Condition>
  <Action ID="DriveTo"><input_port name="gate" type="std::string"/></Action>
  <Action ID="DropCrate"><input_port name="gate" type="std::string"/></Action>
  <Action ID="CarryCrate"><input_port name="gate" type="std::string"/></Action>
  <Action ID="SoundHorn"/>
  <Action ID="LiftCrate"><input_port name="crate" type="std::string"/></Action>
</TreeNodesModel></root>"""

WARD = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveToRoom"><input_port name="room" type="std::string"/></Action>
  <Condition ID="RoomIsEmpty"><input_port name="room" type="std::string"/></Condition>
  <Action ID="WaitSeconds"><input_port name="seconds" type="double"/></Action>
  <Action ID="MistSurface"><input_port name="room" type="std::string"/><input_port name="seconds" type="double"/></Action>
  <Action ID="WipeSurface"><input_port name="room" type="std::string"/></Action>
  <Action ID="LogIssue"><input_port name="room" type="std::string"/><input_port name="note" type="std::string"/></Action>
  <Action ID="HandOverTray"><input_port name="window" type="std::string"/></Action>
  <Action ID="PickTray"/>
  <Condition ID="TrayOnShelf"/>
  <Action ID="BeepTwice"/>
</TreeNodesModel></root>"""

GANTRY = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToBay"><input_port name="bay" type="std::string"/><input_port name="height" type="double"/></Action>
  <Action ID="ScanBay"><input_port name="bay" type="std::string"/><input_port name="expected" type="int"/></Action>
  <Action ID="GoToPoint"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="ReadTag"><input_port name="tag" type="std::string"/><input_port name="max_temp" type="double"/></Action>
  <Action ID="Navigate"><input_port name="location" type="std::string"/></Action>
  <Action ID="ApproachCart"/>
  <Action ID="HookCart"/>
  <Condition ID="TrainIsFull"><input_port name="max_carts" type="int"/></Condition>
  <Action ID="ReleaseCarts"/>
  <Action ID="SprayCoat"><input_port name="part" type="std::string"/><input_port name="speed" type="double"/></Action>
  <Condition ID="LayerThickEnough"><input_port name="min_um" type="int"/></Condition>
  <Action ID="OpenTray"><input_port name="tray" type="int"/></Action>
  <Action ID="SwapTool"><input_port name="tray" type="int"/><input_port name="torque" type="double"/></Action>
  <Action ID="Halt"/>
  <Action ID="Unlock"/>
  <Condition ID="CrackFound"><input_port name="part" type="std::string"/></Condition>
  <Action ID="SealCrack"><input_port name="part" type="std::string"/></Action>
  <Action ID="ReportCrack"><input_port name="part" type="std::string"/></Action>
  <Action ID="PullDrawer"><input_port name="drawer" type="std::string"/></Action>
</TreeNodesModel></root>"""

PLANT = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="move_tote"><input_port name="from_station" type="std::string"/><input_port name="to_station" type="std::string"/></Action>
  <Action ID="scan_label"><output_port name="tote_id" type="std::string"/></Action>
  <Action ID="pause_ms"><input_port name="ms" type="int"/></Action>
  <Condition ID="is_oven_ready"><input_port name="oven" type="std::string"/></Condition>
  <Action ID="load_oven"><input_port name="oven" type="std::string"/><input_port name="tote_id" type="std::string"/></Action>
  <Action ID="fan_on"/>
  <Action ID="fan_off"/>
  <Condition ID="check_air_quality"><input_port name="max_ppm" type="double"/></Condition>
  <Condition ID="IsBatteryLow"><input_port name="percent" type="double"/></Condition>
  <Action ID="sweep_lane"><input_port name="lane" type="int"/></Action>
  <Action ID="go_home"/>
  <Action ID="grip_part"/>
  <Condition ID="part_gripped"/>
  <Action ID="sound_alarm"><input_port name="tone" type="std::string"/></Action>
</TreeNodesModel></root>"""

CELL = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="BaseDriveTo"><input_port name="spot" type="std::string"/></Action>
  <Action ID="BaseReturnToDock"/>
  <Action ID="CamFindPart"><input_port name="min_score" type="double"/><output_port name="part_pose" type="std::string"/></Action>
  <Action ID="ArmPickAt"><input_port name="pose" type="std::string"/><input_port name="force_n" type="double"/></Action>
  <Action ID="ArmPlaceInBin"><input_port name="bin" type="std::string"/></Action>
  <Action ID="ArmGoHome"/>
  <Action ID="ElevCall"><input_port name="floor" type="int"/></Action>
  <Action ID="ElevEnter"/>
  <Action ID="ElevExit"/>
  <Condition ID="IsBinFull"><input_port name="bin" type="std::string"/></Condition>
</TreeNodesModel></root>"""

OVEN = """<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="OvenCheckTemp"><input_port name="min_c" type="double"/></Condition>
  <Action ID="OvenHeat"><input_port name="target_c" type="double"/></Action>
  <Action ID="OvenWait"><input_port name="seconds" type="int"/></Action>
  <Action ID="TrayInsert"><input_port name="tray" type="int"/></Action>
  <Action ID="TrayShake"><input_port name="tray" type="int"/></Action>
  <Action ID="TrayRemove"><input_port name="tray" type="int"/></Action>
  <Action ID="ShowReady"><input_port name="order_id" type="std::string"/></Action>
  <Action ID="CleanOven"/>
</TreeNodesModel></root>"""

LIFT2 = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateTo"><input_port name="location" type="std::string"/></Action>
  <Action ID="LiftCall"><input_port name="floor" type="int"/></Action>
  <Action ID="LiftSelectFloor"><input_port name="floor" type="int"/></Action>
  <Action ID="LiftEnter"/>
  <Condition ID="IsLiftDoorOpen"/>
  <Action ID="WaitSec"><input_port name="sec" type="int"/></Action>
  <Action ID="PlayAnnouncement"><input_port name="text" type="std::string"/></Action>
  <Action ID="GoToBay"><input_port name="bay" type="int"/></Action>
  <Action ID="LatchCart"/>
  <Action ID="DropAtDock"><input_port name="dock" type="std::string"/></Action>
  <Action ID="DropAtBay"/>
  <Condition ID="DockFree"><input_port name="dock" type="std::string"/></Condition>
  <Action ID="WaitMs"><input_port name="ms" type="int"/></Action>
</TreeNodesModel></root>"""

FLY = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="fly_arm"/>
  <Action ID="fly_takeoff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="fly_goto"><input_port name="lat" type="double"/><input_port name="lon" type="double"/></Action>
  <Action ID="fly_photo"><input_port name="pitch_deg" type="int"/></Action>
  <Action ID="fly_return_to_launch"/>
  <Action ID="fly_land"/>
</TreeNodesModel></root>"""

GARDEN = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="goto_pot"><input_port name="pot" type="std::string"/></Action>
  <Condition ID="pot_is_dry"><input_port name="pot" type="std::string"/><input_port name="below_pct" type="int"/></Condition>
  <Action ID="water_pot"><input_port name="pot" type="std::string"/><input_port name="ml" type="int"/></Action>
  <Action ID="note_pot"><input_port name="pot" type="std::string"/><input_port name="text" type="std::string"/></Action>
  <Action ID="return_to_dock"/>
  <Action ID="snapPhoto"><input_port name="lens" type="std::string"/><output_port name="photo_id" type="std::string"/></Action>
  <Action ID="uploadPhoto"><input_port name="photo_id" type="std::string"/></Action>
  <Action ID="trashPot"/>
  <Action ID="pumpWater"><input_port name="seconds" type="int"/></Action>
  <Condition ID="isFlowOk"><input_port name="min_lpm" type="double"/></Condition>
  <Action ID="pauseS"><input_port name="seconds" type="int"/></Action>
</TreeNodesModel></root>"""

IDIOMS = [
    ('a_sequence_with_values_on_the_ports_their_words_name', 'KITCHEN',
     'Go to counter "C2", grasp cup "mug 7", then pour 180 ml of "espresso" and hand it over to guest "Ana". The available actions are: "MoveToCounter", "GraspCup", "PourCoffee", "HandOver"',
     'Sequence[MoveToCounter(counter=C2) GraspCup(cup=mug 7) PourCoffee(ml=180,blend=espresso) HandOver(guest=Ana) ] '),
    ('a_list_of_points_is_one_move_per_point_and_at_each_repeats_the_steps', 'ROVER',
     'Drive to (2, 1), then to (7.5, -4). At each point, take a soil sample 30 cm deep. Use "DriveTo" and "TakeSoilSample".',
     'Sequence[DriveTo(x=2,y=1) TakeSoilSample(depth_cm=30) DriveTo(x=7.5,y=-4) TakeSoilSample(depth_cm=30) ] '),
    ('repeat_n_times_repeats_what_came_before_but_not_the_first_step', 'KITCHEN',
     'First move to counter "A". Grasp cup "c1" and pour 90 ml. Repeat 3 times. Finally park the arm. Use "MoveToCounter", "GraspCup", "PourCoffee" and "ParkArm".',
     'Sequence[MoveToCounter(counter=A) Repeat(num_cycles=3)[Sequence[GraspCup(cup=c1) PourCoffee(ml=90) ] ] ParkArm ] '),
    ('if_otherwise_is_an_if_then_else_on_the_condition', 'KITCHEN',
     'If guest "Bo" is waiting, hand over the cup to guest "Bo"; otherwise say "order ready". Use "GuestIsWaiting", "HandOver" and "SayText".',
     'IfThenElse[GuestIsWaiting(guest=Bo) HandOver(guest=Bo) SayText(text=order ready) ] '),
    ('until_loops_over_the_step_and_ends_on_the_condition', 'KITCHEN',
     'Pour 30 ml of "decaf" until the cup is empty, then park the arm. Use "PourCoffee", "CupIsEmpty", "ParkArm".',
     'Sequence[Fallback[CupIsEmpty RetryUntilSuccessful(num_attempts=-1)[Sequence[PourCoffee(ml=30,blend=decaf) CupIsEmpty ] ] ] ParkArm ] '),
    ('try_again_after_a_recovery_retries_the_job_with_the_recovery_failing', 'ROVER',
     'Send the report to "hub". On failure, return to the lander, then try again, at most 3 attempts. Use "SendReport" and "ReturnToLander".',
     'RetryUntilSuccessful(num_attempts=3)[Fallback[SendReport(station=hub) ForceFailure[ReturnToLander ] ] ] '),
    ('quoted_ids_inline_are_mentions', 'KITCHEN',
     'The robot is tasked to serve coffee. It takes cup "blue" with "GraspCup", pours 200 ml through "PourCoffee" with up to 2 attempts, and finally parks with "ParkArm".',
     'Sequence[GraspCup(cup=blue) RetryUntilSuccessful(num_attempts=2)[PourCoffee(ml=200) ] ParkArm ] '),
    ('comment_style_with_arrows_and_an_else_if_chain', 'SORTER',
     '// 5 times: "GrabParcel"; if "IsFragile" -> "PushToChute" chute "soft"; else if "IsHeavy" -> chute "heavy"; else -> chute "normal".',
     'Repeat(num_cycles=5)[Sequence[GrabParcel IfThenElse[IsFragile PushToChute(chute=soft) IfThenElse[IsHeavy PushToChute(chute=heavy) PushToChute(chute=normal) ] ] ] ] '),
    ('a_count_of_things_repeats_the_step_and_a_value_before_with_id_is_that_nodes', 'SORTER',
     'Take 4 photos of 0.5 s each with lens "macro" ("PhotographParcel"), then grab the parcel.',
     'Sequence[Repeat(num_cycles=4)[PhotographParcel(exposure_s=0.5,lens=macro) ] GrabParcel ] '),
    ('should_x_fail_is_a_recovery_and_otherwise_nothing_keeps_the_else', 'SORTER',
     'Grab the parcel. If it is fragile, push it to chute "soft"; otherwise go on. Should the grab or the push fail, stop the belt. Use "GrabParcel", "IsFragile", "PushToChute", "StopBelt".',
     'Fallback[Sequence[GrabParcel IfThenElse[IsFragile PushToChute(chute=soft) AlwaysSuccess ] ] StopBelt ] '),
    ('retry_the_named_step_if_so_and_keep_checking_until', 'SORTER',
     'Grab the parcel, then push it to chute "A"; retry the push 3 times. Check "IsFragile": if so, stop the belt, else go on. Keep checking "IsHeavy" until it holds.',
     'Sequence[GrabParcel RetryUntilSuccessful(num_attempts=3)[PushToChute(chute=A) ] IfThenElse[IsFragile StopBelt AlwaysSuccess ] RetryUntilSuccessful(num_attempts=-1)[IsHeavy ] ] '),
    ('a_bare_list_of_numbers_is_the_stops_of_an_at_each_and_its_sentences_step_is_done_there', 'ORCHARD',
     'Pick trees 4, 9 and 12 in that order. At each tree, drive over with "MoveToTree", keep picking fruit until the bin is full, then swap the bin.',
     'Sequence[MoveToTree(tree=4) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit BinIsFull ] ] ] SwapBin MoveToTree(tree=9) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit BinIsFull ] ] ] SwapBin MoveToTree(tree=12) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit BinIsFull ] ] ] SwapBin ] '),
    ('each_lap_adds_its_steps_to_the_loop_before', 'ORCHARD',
     'drive to gate "north" 3 laps. each lap, if the leaves are wet, ring the bell, otherwise spray 20 ml. afterwards stop the motor.',
     'Sequence[Repeat(num_cycles=3)[Sequence[MoveToGate(gate=north) IfThenElse[LeavesAreWet RingBell SprayTree(ml=20) ] ] ] StopMotor ] '),
    ('go_there_and_keep_doing_until_loops_over_the_doing_only', 'ORCHARD',
     'Go to tree 5 and keep picking fruit until the bin is full.',
     'Sequence[MoveToTree(tree=5) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit BinIsFull ] ] ] ] '),
    ('do_the_same_at_does_the_step_before_again_with_the_new_value', 'ORCHARD',
     '1. go to tree 2 and pick fruit until the bin is full; 2. do the same at tree 8.',
     'Sequence[MoveToTree(tree=2) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit BinIsFull ] ] ] MoveToTree(tree=8) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit BinIsFull ] ] ] ] '),
    ('repeat_steps_by_number_for_other_values', 'ORCHARD',
     '(1) drive to tree 3; (2) spray 15 ml; (3) repeat (1)-(2) for tree 6 and then for tree 10; (4) ring the bell.',
     'Sequence[MoveToTree(tree=3) SprayTree(ml=15) MoveToTree(tree=6) SprayTree(ml=15) MoveToTree(tree=10) SprayTree(ml=15) RingBell ] '),
    ('a_ports_name_before_a_list_mentions_its_node', 'ORCHARD',
     'Spray 10 ml, then pass gates "A" and "B" and ring the bell.',
     'Sequence[SprayTree(ml=10) MoveToGate(gate=A) MoveToGate(gate=B) RingBell ] '),
    ('the_robots_name_is_no_step', 'ORCHARD',
     'tree sprayer, row 2: drive to tree 4, then cut the motor.',
     'Sequence[MoveToTree(tree=4) StopMotor ] '),
    ('a_summary_after_a_leading_clause_is_no_step', 'ORCHARD',
     'After the storm, the robot is tasked to ring the bell at the trees. It drives to tree 3 and sprays 5 ml, then rings the bell.',
     'Sequence[MoveToTree(tree=3) SprayTree(ml=5) RingBell ] '),
    ('words_that_describe_a_quoted_step_are_that_step', 'ORCHARD',
     '(1) drive to tree 1; (2) wet the leaves using "SprayTree"; (3) ring the bell.',
     'Sequence[MoveToTree(tree=1) SprayTree RingBell ] '),
    ('at_each_stop_if_so_takes_the_stops_own_check_with_a_count_inside_and_a_sentences_otherwise', 'ORCHARD',
     'Visit trees 2, 5 and 8. At each tree, check if the leaves are wet - if they are, do 2 rounds of: pick fruit, then swap the bin. Otherwise, spray 30 ml.',
     'Sequence[MoveToTree(tree=2) IfThenElse[LeavesAreWet Repeat(num_cycles=2)[Sequence[PickFruit SwapBin ] ] SprayTree(ml=30) ] MoveToTree(tree=5) IfThenElse[LeavesAreWet Repeat(num_cycles=2)[Sequence[PickFruit SwapBin ] ] SprayTree(ml=30) ] MoveToTree(tree=8) IfThenElse[LeavesAreWet Repeat(num_cycles=2)[Sequence[PickFruit SwapBin ] ] SprayTree(ml=30) ] ] '),
    ('wait_until_waits_on_the_check_alone', 'ORCHARD',
     'wait until the bin is full, then ring the bell.',
     'Sequence[RetryUntilSuccessful(num_attempts=-1)[BinIsFull ] RingBell ] '),
    ('each_round_goes_before_the_check_that_ends_the_loop', 'ORCHARD',
     'keep going until the bin is full. each round: pick fruit, then ring the bell. once the bin is full, stop the motor.',
     'Sequence[Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit RingBell BinIsFull ] ] ] StopMotor ] '),
    ('if_not_redo_with_a_count_retries_the_step_and_its_check', 'ORCHARD',
     'drive to tree 4, then spray 10 ml followed by a check that the leaves are wet; if the leaves arent wet, redo the spray + check, at most 3 tries.',
     'Sequence[MoveToTree(tree=4) RetryUntilSuccessful(num_attempts=3)[Sequence[SprayTree(ml=10) LeavesAreWet ] ] ] '),
    ('a_choice_on_a_retried_check_is_on_the_retrys_outcome', 'ORCHARD',
     'pick fruit and check the bin is full, up to 4 tries. if the bin is full, swap the bin, otherwise ring the bell.',
     'IfThenElse[RetryUntilSuccessful(num_attempts=4)[Sequence[PickFruit BinIsFull ] ] SwapBin RingBell ] '),
    ('a_count_before_a_colon_repeats_what_follows_and_an_action_not_to_do_is_no_step', 'ORCHARD',
     'drive to gate "G1" , then 3 times: pick fruit, swap the bin. then go to gate "G2" and dont spray anything.',
     'Sequence[MoveToGate(gate=G1) Repeat(num_cycles=3)[Sequence[PickFruit SwapBin ] ] MoveToGate(gate=G2) ] '),
    ('a_comment_title_is_no_step_bare_codes_are_values_and_for_a_list_colon_is_at_each_with_a_cycles_port', 'LAB',
     '// prep plate P7\npick up a tip from rack T1\n-> for wells C1, C2, C3: aspirate 10 uL from "R1" -> dispense 10 uL into the well -> mix that well, 4 cycles\n-> eject the tip',
     'Sequence[PickUpTip(rack=T1) Aspirate(volume_ul=10,well=R1) Dispense(volume_ul=10,well=C1) MixWell(cycles=4,well=C1) Aspirate(volume_ul=10,well=R1) Dispense(volume_ul=10,well=C2) MixWell(cycles=4,well=C2) Aspirate(volume_ul=10,well=R1) Dispense(volume_ul=10,well=C3) MixWell(cycles=4,well=C3) EjectTip ] '),
    ('after_each_step_goes_into_the_loop_a_check_verb_before_that_is_the_check_and_if_it_is_not_is_a_fallback', 'LAB',
     'The liquid handler is tasked to fill the plate. It advances the carriage in steps of 9 mm until the carriage is at the end; after each step it checks that the tip is seated at 0.5 N and, if it is not, records a fault labelled "tip-loss".',
     'Fallback[CarriageAtEnd RetryUntilSuccessful(num_attempts=-1)[Sequence[AdvanceCarriage(length_mm=9) Fallback[TipIsSeated(min_force=0.5) RecordFault(label=tip-loss) ] CarriageAtEnd ] ] ] '),
    ('a_count_before_the_steps_own_words_repeats_it', 'LAB',
     'pick up a tip from rack T1, then 3 plate shakes.',
     'Sequence[PickUpTip(rack=T1) Repeat(num_cycles=3)[ShakePlate ] ] '),
    ('with_on_and_without_switch_a_bool_port', 'LAB',
     'shake the plate with fast on, then shake the plate without fast',
     'Sequence[ShakePlate(fast=true) ShakePlate(fast=false) ] '),
    ('a_choice_inside_a_loop_until_stays_in_the_loop_and_out_of_negates_the_check_just_made', 'LAB',
     'loop until the carriage is at the end: advance 5 mm, and check that the tip is seated at 0.4 N; if it is out of place, record a fault labelled "slip", otherwise just continue',
     'Fallback[CarriageAtEnd RetryUntilSuccessful(num_attempts=-1)[Sequence[AdvanceCarriage(length_mm=5) IfThenElse[Inverter[TipIsSeated(min_force=0.4) ] RecordFault(label=slip) AlwaysSuccess ] CarriageAtEnd ] ] ] '),
    ('an_if_clause_naming_no_other_check_is_about_the_check_just_made_and_otherwise_keeps_its_count', 'ORCHARD',
     'Visit trees 3 and 6. At each tree, check "LeavesAreWet": if someone sprayed them, ring the bell; otherwise do 2 rounds of picking fruit.',
     'Sequence[MoveToTree(tree=3) IfThenElse[LeavesAreWet RingBell Repeat(num_cycles=2)[PickFruit ] ] MoveToTree(tree=6) IfThenElse[LeavesAreWet RingBell Repeat(num_cycles=2)[PickFruit ] ] ] '),
    ('goes_is_go', 'ORCHARD',
     'it goes to tree 4 and picks fruit',
     'Sequence[MoveToTree(tree=4) PickFruit ] '),
    ('a_list_of_records_gives_each_stop_its_values', 'ORCHARD',
     'Trees: tree 4 gets 20 ml, tree 9 gets 35 ml. At each tree, drive there and spray it.',
     'Sequence[MoveToTree(tree=4) SprayTree(ml=20) MoveToTree(tree=9) SprayTree(ml=35) ] '),
    ('a_failure_that_moves_on_to_the_next_stop_recovers_at_each_stop', 'ORCHARD',
     'Pick trees 1, 2 and 3. At each tree, drive over and pick fruit. If picking fails at a tree, ring the bell and move on to the next tree.',
     'Sequence[MoveToTree(tree=1) Fallback[PickFruit RingBell ] MoveToTree(tree=2) Fallback[PickFruit RingBell ] MoveToTree(tree=3) Fallback[PickFruit RingBell ] ] '),
    ('a_retry_of_a_named_step_wraps_it_at_every_stop', 'ORCHARD',
     'visit trees 5 and 6, at each one pick fruit and swap the bin. swapping can jam, so give it up to 2 tries.',
     'Sequence[MoveToTree(tree=5) PickFruit RetryUntilSuccessful(num_attempts=2)[SwapBin ] MoveToTree(tree=6) PickFruit RetryUntilSuccessful(num_attempts=2)[SwapBin ] ] '),
    ('wait_until_a_value_is_the_one_condition_that_takes_it', 'LAB',
     'wait until the gauge reads 0.3 N, then eject the tip.',
     'Sequence[RetryUntilSuccessful(num_attempts=-1)[TipIsSeated(min_force=0.3) ] EjectTip ] '),
    ('a_first_step_with_a_value_is_the_action_that_takes_it_and_has_its_word', 'LAB',
     'First prime the carriage to 12 mm, then eject the tip.',
     'Sequence[AdvanceCarriage(length_mm=12) EjectTip ] '),
    ('a_number_before_a_ports_name_mentions_its_node', 'LAB',
     'aspirate 5 uL from "A1", then run 4 cycles in well "A1".',
     'Sequence[Aspirate(volume_ul=5,well=A1) MixWell(cycles=4,well=A1) ] '),
    ('a_run_of_numbers_after_a_step_written_again_is_one_step_per_number', 'ORCHARD',
     'Drive to tree 4, then trees 7, 8 and 9. At each tree, spray 5 ml.',
     'Sequence[MoveToTree(tree=4) SprayTree(ml=5) MoveToTree(tree=7) SprayTree(ml=5) MoveToTree(tree=8) SprayTree(ml=5) MoveToTree(tree=9) SprayTree(ml=5) ] '),
    ('a_count_sentence_without_steps_repeats_what_came_before', 'ORCHARD',
     'Spray 10 ml, then do 3 runs total, one after another.',
     'Repeat(num_cycles=3)[SprayTree(ml=10) ] '),
    ('a_step_written_again_for_each_value_of_a_list_keeps_its_other_values', 'LAB',
     'aspirate 5 uL from wells "A1", "A2" and "A3", then eject the tip.',
     'Sequence[Aspirate(volume_ul=5,well=A1) Aspirate(volume_ul=5,well=A2) Aspirate(volume_ul=5,well=A3) EjectTip ] '),
    ('the_conditions_value_goes_to_there_in_its_branch_and_in_both_cases_is_after_the_choice', 'YARD',
     'Lift crate "K9". If gate "G2" is open, drive there and drop the crate, otherwise take it to gate "G3" with "CarryCrate"; in both cases sound the horn.',
     'Sequence[LiftCrate(crate=K9) IfThenElse[GateIsOpen(gate=G2) Sequence[DriveTo(gate=G2) DropCrate(gate=G2) ] Sequence[CarryCrate(gate=G3) ] ] SoundHorn ] '),
    ('a_robot_verb_in_the_otherwise_branch_is_the_step_whose_port_its_words_name', 'YARD',
     'Lift crate "K9". If gate "G2" is open, carry the crate there, otherwise take it to gate "G3"; either way sound the horn.',
     'Sequence[LiftCrate(crate=K9) IfThenElse[GateIsOpen(gate=G2) CarryCrate(gate=G2) CarryCrate(gate=G3) ] SoundHorn ] '),
    ('should_x_fail_recovers_from_x_on', 'ORCHARD',
     'Pick fruit, then swap the bin. Should the swap fail, ring the bell.',
     'Sequence[PickFruit Fallback[SwapBin RingBell ] ] '),
    ('for_a_list_keep_until_with_a_cap_and_moving_on_is_a_capped_loop_that_cannot_fail_at_each_stop', 'ORCHARD',
     'for trees 1 and 2, keep picking fruit until the bin is full, giving up after at most 4 picks and moving on to the next one.',
     'Sequence[MoveToTree(tree=1) ForceSuccess[RetryUntilSuccessful(num_attempts=4)[Sequence[PickFruit BinIsFull ] ] ] MoveToTree(tree=2) ForceSuccess[RetryUntilSuccessful(num_attempts=4)[Sequence[PickFruit BinIsFull ] ] ] ] '),
    ('keep_doing_both_until_loops_the_last_two_and_still_not_after_is_a_recovery', 'LAB',
     'eject the tip, then aspirate 5 uL from "A1" and check whether the tip is seated; keep doing both until it is, at most 3 checks. if it still is not seated after that, record a fault labelled "stuck".',
     'Fallback[Sequence[EjectTip RetryUntilSuccessful(num_attempts=3)[Sequence[Aspirate(volume_ul=5,well=A1) TipIsSeated ] ] ] RecordFault(label=stuck) ] '),
    ('a_table_under_for_each_below_gives_each_stop_its_row_and_the_steps_until_finally', 'ORCHARD',
     'for each tree below:\ntree | ml\n4 | 20\n9 | 35\n- drive to the tree\n- spray it\nfinally ring the bell',
     'Sequence[MoveToTree(tree=4) SprayTree(ml=20) MoveToTree(tree=9) SprayTree(ml=35) RingBell ] '),
    ('a_bare_step_of_a_related_node_takes_the_value_of_the_step_before_it', 'YARD',
     'Lift crate "K9" and carry it to gate "G1". Later drop the crate, then lift crate "K2".',
     'Sequence[LiftCrate(crate=K9) CarryCrate(gate=G1) DropCrate(gate=G1) LiftCrate(crate=K2) ] '),
    ('a_failure_of_a_step_done_at_every_stop_recovers_the_whole_job', 'ORCHARD',
     'Visit trees 1 and 2. At each tree, pick fruit and spray 5 ml. If the picking fails at any tree, stop the motor.',
     'Fallback[Sequence[MoveToTree(tree=1) PickFruit SprayTree(ml=5) MoveToTree(tree=2) PickFruit SprayTree(ml=5) ] StopMotor ] '),
    ('n_full_rounds_in_the_summary_repeats_the_whole_job', 'ORCHARD',
     'The robot is tasked to tend the orchard for 2 full rounds. In each round it drives to tree 3 and sprays 4 ml.',
     'Repeat(num_cycles=2)[Sequence[MoveToTree(tree=3) SprayTree(ml=4) ] ] '),
    ('a_value_said_before_the_first_step_goes_to_every_step_with_its_port', 'LAB',
     'for well "C4" the handler has to aspirate 5 uL, then dispense 5 uL, then mix it 3 cycles.',
     'Sequence[Aspirate(well=C4,volume_ul=5) Dispense(volume_ul=5,well=C4) MixWell(cycles=3,well=C4) ] '),
    ('a_procedure_one_step_a_line_keeps_its_lines', 'LAB',
     '// plate run\npick up a tip from rack "T2"\nrepeat 3 times: aspirate 5 uL from "A1" -> dispense 5 uL into "B1"\nthen eject the tip',
     'Sequence[PickUpTip(rack=T2) Repeat(num_cycles=3)[Sequence[Aspirate(volume_ul=5,well=A1) Dispense(volume_ul=5,well=B1) ] ] EjectTip ] '),
    ('keep_doing_this_until_loops_the_job_so_far', 'ORCHARD',
     '- pick fruit\n- if the leaves are wet, ring the bell\n- keep doing this until the bin is full',
     'Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit Fallback[Inverter[LeavesAreWet ] RingBell ] BinIsFull ] ] ] '),
    ('if_anything_goes_wrong_on_the_way_to_a_value_recovers_that_step', 'YARD',
     'lift crate "K1", drive to gate "G1", then carry the crate to gate "G2". if anything goes wrong on the way to "G2" it should sound the horn.',
     'Sequence[LiftCrate(crate=K1) DriveTo(gate=G1) Fallback[CarryCrate(gate=G2) SoundHorn ] ] '),
    ('a_per_stop_recovery_covers_the_failing_step_and_the_rest_of_its_stop', 'YARD',
     'for gates "G1" and "G2": drive there, lift crate "K5" (up to 2 tries), then drop the crate. if lifting still fails, sound the horn and move on to the next one.',
     'Sequence[DriveTo(gate=G1) Fallback[Sequence[RetryUntilSuccessful(num_attempts=2)[LiftCrate(crate=K5) ] DropCrate(gate=G1) ] SoundHorn ] DriveTo(gate=G2) Fallback[Sequence[RetryUntilSuccessful(num_attempts=2)[LiftCrate(crate=K5) ] DropCrate(gate=G2) ] SoundHorn ] ] '),
    ('repeats_the_following_until_loops_the_steps_after_the_colon', 'ORCHARD',
     'Drive to tree 2, then repeats the following until the bin is full: pick fruit, then swap the bin.',
     'Sequence[MoveToTree(tree=2) Fallback[BinIsFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickFruit SwapBin BinIsFull ] ] ] ] '),
    ('should_x_fail_it_is_retried_is_a_retry_of_x', 'ORCHARD',
     'pick fruit; should the picking fail, it is retried, with at most 4 attempts.',
     'RetryUntilSuccessful(num_attempts=4)[PickFruit ] '),
    ('records_after_the_stops_give_each_stop_more_values_and_after_verbing_each_adds_a_check_that_aborts', 'LAB',
     'for wells "A1" and "B1": aspirate 5 uL from the well, then mix the well. "A1" is mixed 3 cycles, "B1" is mixed 5 cycles. after mixing each well, check that the tip is seated at 0.2 N; if it is not, abort the whole task as failed.',
     'Sequence[Aspirate(volume_ul=5,well=A1) MixWell(well=A1,cycles=3) Fallback[TipIsSeated(min_force=0.2) AlwaysFailure ] Aspirate(volume_ul=5,well=B1) MixWell(well=B1,cycles=5) Fallback[TipIsSeated(min_force=0.2) AlwaysFailure ] ] '),
    ('a_failure_that_carries_on_with_the_next_step_recovers_the_failing_step_alone', 'YARD',
     'for gates "G1" and "G2": drive there, drop the crate and lift crate "K1". Should the drop fail at a gate, sound the horn and carry on with the lifting.',
     'Sequence[DriveTo(gate=G1) Fallback[DropCrate(gate=G1) SoundHorn ] LiftCrate(crate=K1) DriveTo(gate=G2) Fallback[DropCrate(gate=G2) SoundHorn ] LiftCrate(crate=K1) ] '),
    ('a_comment_for_list_opens_a_block_until_after_both', 'LAB',
     '// for wells "A1" then "B1":\n//   aspirate 5 uL -> dispense 5 uL (up to 2 tries)\n// after both wells: eject the tip',
     'Sequence[Aspirate(volume_ul=5,well=A1) RetryUntilSuccessful(num_attempts=2)[Dispense(volume_ul=5,well=A1) ] Aspirate(volume_ul=5,well=B1) RetryUntilSuccessful(num_attempts=2)[Dispense(volume_ul=5,well=B1) ] EjectTip ] '),
    ('a_wait_and_check_again_until_it_holds_is_a_loop_on_the_check_with_the_wait_between', 'WARD',
     "go to room \"R4\" first. then check if the room is empty, and if its not wait 15 s and check again, keep doing that until it is empty.",
     'Sequence[DriveToRoom(room=R4) RetryUntilSuccessful(num_attempts=-1)[Fallback[RoomIsEmpty(room=R4) ForceFailure[WaitSeconds(seconds=15) ] ] ] ] '),
    ('n_rounds_of_gerunds_repeats_them_all_and_a_failure_in_the_x_part_recovers_those_steps', 'WARD',
     "drive to room \"R4\". do 3 rounds of misting the surface for 5 s and then wiping the surface. if anything goes wrong in the mist/wipe part just log an issue saying \"surface not done\"",
     'Sequence[DriveToRoom(room=R4) Fallback[Repeat(num_cycles=3)[Sequence[MistSurface(seconds=5,room=R4) WipeSurface(room=R4) ] ] LogIssue(note=surface not done,room=R4) ] ] '),
    ('if_not_does_the_step_skip_it_lets_the_part_fail_and_last_is_an_adverb', 'WARD',
     "first check theres a tray on the shelf, if not pick a tray. then mist the surface for 4 s and wipe the surface, if anything goes wrong in the surface part just skip it. last hand the tray out at window \"W2\"",
     'Sequence[Fallback[TrayOnShelf PickTray ] ForceSuccess[Sequence[MistSurface(seconds=4) WipeSurface ] ] HandOverTray(window=W2) ] '),
    ('rounds_of_a_gerund_end_at_a_step_that_is_no_gerund_and_a_name_carries_forward_only', 'WARD',
     "do 2 rounds of misting the surface for 3 s, then drive to room \"R9\".",
     'Sequence[Repeat(num_cycles=2)[MistSurface(seconds=3) ] DriveToRoom(room=R9) ] '),
    ('a_lowercase_code_is_a_name_and_saying_gives_the_text_port', 'WARD',
     "drive to room east-4, wipe the surface, then log an issue saying \"done\".",
     'Sequence[DriveToRoom(room=east-4) WipeSurface(room=east-4) LogIssue(note=done,room=east-4) ] '),
    ('records_between_dashes_inside_a_sentence_are_the_stops_and_their_values', 'GANTRY',
     "then, for each bay in order — \"B-3\" at a height of 1.2 m with 10 expected items, \"B-7\" at 2.5 m with 4 expected items — it moves to the bay at that height and scans the bay with that expected count.",
     'Sequence[MoveToBay(height=1.2,bay=B-3) ScanBay(expected=10,bay=B-3) MoveToBay(bay=B-7,height=2.5) ScanBay(expected=4,bay=B-7) ] '),
    ('same_deal_at_with_values_of_several_kinds_is_one_copy_with_them_all_and_go_to_a_point_is_the_point_move', 'GANTRY',
     "go to (1, 2) and read tag \"T1\" with max 40 C. then same deal at (4.5, 0), tag \"T9\", max 55 C.",
     'Sequence[GoToPoint(x=1,y=2) ReadTag(tag=T1,max_temp=40) GoToPoint(x=4.5,y=0) ReadTag(tag=T9,max_temp=55) ] '),
    ('a_place_named_by_a_word_of_an_earlier_quoted_name_and_repeatedly_keeps_the_move_in_the_loop', 'GANTRY',
     "The robot collects carts at \"Dock North\" and brings them to \"Yard 4\". It first navigates to the dock. Then it repeatedly approaches a cart and hooks it, until the train is full with 5 carts. Finally it navigates to the yard and lets go of the carts with \"ReleaseCarts\".",
     'Sequence[Navigate(location=Dock North) Fallback[TrainIsFull(max_carts=5) RetryUntilSuccessful(num_attempts=-1)[Sequence[ApproachCart HookCart TrainIsFull(max_carts=5) ] ] ] Navigate(location=Yard 4) ReleaseCarts ] '),
    ('after_the_nth_x_is_a_time_checks_whether_takes_the_condition_with_the_value_and_the_same_speed_is_the_earlier_one', 'GANTRY',
     "spray a coat on part \"lid\" at 0.3 m/s. after the second coat it checks whether the layer is at least 80 um thick; if it is not, it sprays one more coat on the part at the same speed.",
     'Sequence[SprayCoat(part=lid,speed=0.3) Fallback[LayerThickEnough(min_um=80) SprayCoat(speed=0.3,part=lid) ] ] '),
    ('a_for_list_inside_an_arrow_chain_ends_at_the_next_arrow', 'GANTRY',
     "\"Halt\" -> for trays 2, 5 and 8: \"OpenTray\" at that tray, then \"SwapTool\" at that tray to 30 Nm -> \"Unlock\"",
     'Sequence[Halt OpenTray(tray=2) SwapTool(tray=2,torque=30) OpenTray(tray=5) SwapTool(tray=5,torque=30) OpenTray(tray=8) SwapTool(tray=8,torque=30) Unlock ] '),
    ('a_presence_check_a_failure_inside_the_branch_recovers_there_and_if_not_just_go_on_adds_nothing', 'GANTRY',
     "for parts \"P1\" and \"P2\": look for a crack on the part. if theres a crack, seal it, up to 2 tries, and if the seal still doesnt hold report the crack for that part. if theres no crack just go on to the next part.",
     'Sequence[Fallback[Inverter[CrackFound(part=P1) ] Fallback[RetryUntilSuccessful(num_attempts=2)[SealCrack(part=P1) ] ReportCrack(part=P1) ] ] Fallback[Inverter[CrackFound(part=P2) ] Fallback[RetryUntilSuccessful(num_attempts=2)[SealCrack(part=P2) ] ReportCrack(part=P2) ] ] ] '),
    ('a_plain_word_before_a_port_name_is_its_value', 'GANTRY',
     "pull the top drawer, then spray a coat at 0.2 m/s.",
     'Sequence[PullDrawer(drawer=top) SprayCoat(speed=0.2) ] '),
    ('a_casual_summary_gives_its_value_to_every_step_with_that_port', 'GANTRY',
     "ok so the bot has to paint part \"door\". spray a coat at 0.5 m/s, then, for trays 1 and 4 open the tray.",
     'Sequence[SprayCoat(speed=0.5,part=door) OpenTray(tray=1) OpenTray(tray=4) ] '),
    ('bare_identifiers_are_names_check_every_n_s_whether_polls_with_the_wait_between_and_at_most_n_checks_caps_it', 'PLANT',
     "move the tote from station IN_1 to station OVEN_B and scan the label. then wait for the oven: check every 2 s whether oven OVEN_B is ready, at most 30 checks. then load the oven with the scanned tote.",
     'Sequence[move_tote(from_station=IN_1,to_station=OVEN_B) scan_label(tote_id={tote_id}) RetryUntilSuccessful(num_attempts=30)[Fallback[is_oven_ready(oven=OVEN_B) ForceFailure[pause_ms(ms=2000) ] ] ] load_oven(oven=OVEN_B,tote_id={tote_id}) ] '),
    ('poll_every_n_ms_with_give_up_after_n_minutes_is_a_timeout_around_the_poll', 'PLANT',
     "poll \"is_oven_ready\" for oven \"O2\" every 500 ms, but give up after 3 minutes. then switch the fan on.",
     'Sequence[Timeout(msec=180000)[RetryUntilSuccessful(num_attempts=-1)[Fallback[is_oven_ready(oven=O2) ForceFailure[pause_ms(ms=500) ] ] ] ] fan_on ] '),
    ('a_time_limit_clause_naming_earlier_steps_limits_them_and_whether_it_completes_or_not_the_job_goes_on', 'PLANT',
     "sweep lanes 1, 2 and 3. The whole lane sweep has a hard limit of 10 minutes: whether it completes or the time runs out, the fan is switched off and the robot goes home.",
     'Sequence[ForceSuccess[Timeout(msec=600000)[Sequence[sweep_lane(lane=1) sweep_lane(lane=2) sweep_lane(lane=3) ] ] ] fan_off go_home ] '),
    ('the_x_and_check_step_attempted_n_times_retries_the_step_with_its_check_and_once_x_is_a_time', 'PLANT',
     "grip the part, checking that the part is gripped each time; the grip-and-check step may be attempted up to 3 times. Once gripped, switch the fan on.",
     'Sequence[RetryUntilSuccessful(num_attempts=3)[Sequence[grip_part part_gripped ] ] fan_on ] '),
    ('a_condition_monitored_the_whole_time_guards_the_job_reactively_and_its_if_clause_is_the_recovery', 'PLANT',
     "switch the fan on, then sweep lanes 4 and 5 and go home. The air quality must be monitored the whole time; if it exceeds 40 ppm, the robot switches the fan off and sounds the alarm with tone \"long\".",
     'Fallback[ReactiveSequence[check_air_quality(max_ppm=40) Sequence[fan_on sweep_lane(lane=4) sweep_lane(lane=5) go_home ] ] Sequence[fan_off sound_alarm(tone=long) ] ] '),
    ('a_guard_during_step_n_covers_that_step_and_go_straight_to_step_m_lets_the_job_go_on', 'PLANT',
     "1. sweep lane 1.\n2. sweep lane 2, then lane 3.\n3. go home.\nDuring step 2 the battery must stay above 20 %. If it drops below that, abandon the remaining lanes and go straight to step 3.",
     'Sequence[sweep_lane(lane=1) ForceSuccess[ReactiveSequence[Inverter[IsBatteryLow(percent=20) ] Sequence[sweep_lane(lane=2) sweep_lane(lane=3) ] ] ] go_home ] '),
    ('a_namespace_first_word_is_no_verb_the_pick_itself_is_no_step_then_it_goes_on_at_each_stop_and_an_output_feeds_an_input_named_by_its_last_word', 'CELL',
     "drive the base to spot \"S1\", then spot \"S2\". at each spot look for a part with min score 0.9 and pick it at 4 N — the pick itself can slip so give it up to 2 tries. then drop it in bin B_7. after the last spot bring the arm home and send the base back to the dock.",
     'Sequence[BaseDriveTo(spot=S1) CamFindPart(min_score=0.9,part_pose={part_pose}) RetryUntilSuccessful(num_attempts=2)[ArmPickAt(force_n=4,pose={part_pose}) ] ArmPlaceInBin(bin=B_7) BaseDriveTo(spot=S2) CamFindPart(min_score=0.9,part_pose={part_pose}) RetryUntilSuccessful(num_attempts=2)[ArmPickAt(force_n=4,pose={part_pose}) ] ArmPlaceInBin(bin=B_7) ArmGoHome BaseReturnToDock ] '),
    ('namespaced_ids_are_mentioned_by_their_verb_and_noun', 'CELL',
     "call the elevator to floor 3, enter it and exit at the top.",
     'Sequence[ElevCall(floor=3) ElevEnter ElevExit ] '),
    ('a_title_gives_the_job_its_values_nx_repeats_a_bare_duration_is_a_wait_an_arrow_ends_the_if_branch_needs_to_be_at_least_is_the_check_and_again_is_a_step', 'OVEN',
     "order B9, tray 3: oven needs to be at least 200C, if its not heat it to 220 first -> insert tray 3 -> 60 s -> remove it, shake 2x, insert again -> another 30 s -> remove -> show B9 ready",
     'Sequence[Fallback[OvenCheckTemp(min_c=200) OvenHeat(target_c=220) ] TrayInsert(tray=3) OvenWait(seconds=60) TrayRemove(tray=3) Repeat(num_cycles=2)[TrayShake(tray=3) ] TrayInsert(tray=3) OvenWait(seconds=30) TrayRemove(tray=3) ShowReady(order_id=B9) ] '),
    ('if_not_wait_and_check_again_max_n_checks_is_a_capped_poll_never_opens_recovers_it_and_dont_go_further_fails', 'LIFT2',
     "go to lobby L_2 and call the lift to floor 1. wait for the doors: check if theyre open, if not wait 3 sec and check again, max 10 checks. if the doors never open, announce \"lift down\" and dont go any further. then select floor 5.",
     'Sequence[NavigateTo(location=L_2) LiftCall(floor=1) Fallback[RetryUntilSuccessful(num_attempts=10)[Fallback[IsLiftDoorOpen ForceFailure[WaitSec(sec=3) ] ] ] Sequence[PlayAnnouncement(text=lift down) AlwaysFailure ] ] LiftSelectFloor(floor=5) ] '),
    ('shall_is_a_summary_before_doing_x_puts_x_after_the_poll_the_wait_in_the_periods_unit_and_not_in_time_aborts', 'LIFT2',
     "The transfer robot shall carry the carts in bays 1, 2 and 3 to dock \"D4\". For each cart: go to the bay with the bay number and latch the cart. Before dropping it at D4, wait until \"DockFree\" reports D4 free, polling every 200 ms for at most 20 polls. If the dock is not free in time, the whole sequence is aborted.",
     'Fallback[Sequence[GoToBay(bay=1) LatchCart RetryUntilSuccessful(num_attempts=20)[Fallback[DockFree(dock=D4) ForceFailure[WaitMs(ms=200) ] ] ] DropAtDock(dock=D4) GoToBay(bay=2) LatchCart RetryUntilSuccessful(num_attempts=20)[Fallback[DockFree(dock=D4) ForceFailure[WaitMs(ms=200) ] ] ] DropAtDock(dock=D4) GoToBay(bay=3) LatchCart RetryUntilSuccessful(num_attempts=20)[Fallback[DockFree(dock=D4) ForceFailure[WaitMs(ms=200) ] ] ] DropAtDock(dock=D4) ] AlwaysFailure ] '),
    ('keep_an_eye_on_x_the_whole_time_guards_the_job_and_the_if_clause_after_a_dash_gives_its_limit_and_recovery', 'PLANT',
     "sweep lanes 1 and 2, then go home. also keep an eye on the air quality the whole time - if it goes over 30 ppm switch the fan on and sound the alarm with tone \"short\".",
     'Fallback[ReactiveSequence[check_air_quality(max_ppm=30) Sequence[sweep_lane(lane=1) sweep_lane(lane=2) go_home ] ] Sequence[fan_on sound_alarm(tone=short) ] ] '),
    ('must_remain_at_or_below_throughout_guards_and_should_x_rise_above_is_the_recovery', 'PLANT',
     "The robot sweeps lane 7 and then goes home. Air quality must remain at or below 25 ppm throughout. Should the air quality rise above that value, the robot switches the fan off and goes home.",
     'Fallback[ReactiveSequence[check_air_quality(max_ppm=25) Sequence[sweep_lane(lane=7) go_home ] ] Sequence[fan_off go_home ] ] '),
    ('start_of_every_round_goes_first_in_the_loop_in_a_round_goes_in_it_and_the_wait_after_each_round_stays_last', 'OVEN',
     "1. Heat the oven to 200.\n2. Do three rounds, waiting 30 s after each round.\n3. Start of every round: insert tray 1.\n4. In a round, shake tray 1 and then remove tray 1.",
     'Sequence[OvenHeat(target_c=200) Repeat(num_cycles=3)[Sequence[TrayInsert(tray=1) TrayShake(tray=1) TrayRemove(tray=1) OvenWait(seconds=30) ] ] ] '),
    ('take_off_is_takeoff_the_count_of_a_listed_visit_is_its_size_and_initials_name_a_node', 'FLY',
     "1. Arm and take off to 20 m.\n2. Visit the two corners in this order: (1.5, 2.5), (3.5, 4.5). At each corner take a photo at -45 deg.\n3. RTL, then land.",
     'Sequence[fly_arm fly_takeoff(altitude_m=20) fly_goto(lat=1.5,lon=2.5) fly_photo(pitch_deg=-45) fly_goto(lat=3.5,lon=4.5) fly_photo(pitch_deg=-45) fly_return_to_launch fly_land ] '),
    ('an_if_it_isnt_line_is_the_else_of_the_choice_before_the_check_just_made_takes_the_clauses_limit_and_back_to_x_returns', 'GARDEN',
     "Watering round\n- pots P1, P2, in that order\n- at each pot go there and check whether the pot is dry: if it's drier than 25%, water it with 300 ml and note \"watered\"\n- if it isn't dry, note \"fine\" and move on\n- back to dock at the end",
     'Sequence[goto_pot(pot=P1) IfThenElse[pot_is_dry(below_pct=25,pot=P1) Sequence[water_pot(ml=300,pot=P1) note_pot(text=watered,pot=P1) ] note_pot(text=fine,pot=P1) ] goto_pot(pot=P2) IfThenElse[pot_is_dry(below_pct=25,pot=P2) Sequence[water_pot(ml=300,pot=P2) note_pot(text=watered,pot=P2) ] note_pot(text=fine,pot=P2) ] return_to_dock ] '),
    ('a_light_verbs_object_is_the_act_a_bare_id_is_a_mention_and_cant_be_done_after_n_attempts_retries_then_recovers', 'GARDEN',
     "grab a shot with the \"macro\" lens, then uploadPhoto. if the photo can't be uploaded after 2 attempts, trash the pot.",
     'Sequence[snapPhoto(lens=macro,photo_id={photo_id}) Fallback[RetryUntilSuccessful(num_attempts=2)[uploadPhoto(photo_id={photo_id}) ] trashPot ] ] '),
]


@pytest.mark.parametrize("pal,description,expected", [c[1:] for c in IDIOMS], ids=[c[0] for c in IDIOMS])
def test_each_idiom_gives_its_tree(tmp_path, pal, description, expected):
    assert _drafted(description, _pal(tmp_path, globals()[pal])) == expected


def test_put_back_is_replace_and_by_one_is_a_number():
    toks = tokens("put the lid back on, then descend by one floor")
    assert toks[0].stem == stem("replace") and stem("put") != stem("replace")
    one = [t for t in toks if t.stem == "one"]
    assert one and one[0].kind == "number" and one[0].text == "1"
    assert all(t.kind == "word" for t in tokens("pick one item") if t.text == "one")


def test_the_draft_never_raises_on_cut_mixed_or_shuffled_descriptions(tmp_path):
    """Every idiom's description cut at many points, with its punctuation swapped and its sentences shuffled,
    on its own palette and on another's: a draft or None, never an error."""
    import random
    rng = random.Random(7)
    pals = {name: _pal(tmp_path, globals()[name], name + ".xml") for name in {c[1] for c in IDIOMS}}
    for _name, pal_name, description, _expected in IDIOMS:
        texts = [description[:k] for k in range(1, len(description), 7)]
        texts += [description.replace(",", sep) for sep in (";", " ->", "\n", " and", ":")]
        parts = description.split(". ")
        for _ in range(3):
            rng.shuffle(parts)
            texts.append(". ".join(parts))
        for text in texts:
            for pal in (pals[pal_name], pals[rng.choice(sorted(pals))]):
                out = draft(text, pal)
                assert out is None or out.startswith("<root")


LIFT = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ApproachStation"><input_port name="station" type="std::string"/></Action>
  <Action ID="PressElevatorButton"/>
  <Condition ID="ContainerFull"/>
  <Action ID="PickNextItem"/>
</TreeNodesModel></root>"""


def test_a_listed_node_is_mentioned_by_one_word_of_its_own(tmp_path):
    """ "The available actions are: ..." says which nodes the job uses: one word of a listed node's own is then
    enough ("call the elevator" for PressElevatorButton, "the bin is full" for ContainerFull); unlisted, not."""
    pal = _pal(tmp_path, LIFT, "lift.xml")
    text = 'Approach "lab 4" and call the elevator'
    assert _drafted(text + '. The available actions are: "ApproachStation", "PressElevatorButton".', pal) == \
        "Sequence[ApproachStation(station=lab 4) PressElevatorButton ] "
    assert _drafted(text + ".", pal) == "ApproachStation(station=lab 4) "
    assert _drafted('Keep going until the bin is full: pick the next item. Use "PickNextItem" and "ContainerFull".', pal) == \
        "Fallback[ContainerFull RetryUntilSuccessful(num_attempts=-1)[Sequence[PickNextItem ContainerFull ] ] ] "

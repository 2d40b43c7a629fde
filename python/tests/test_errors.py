"""Layer: errors. Every core error raises its own class (by kind) with the core's message,
which names the file and the field, or the argument."""

from __future__ import annotations

import numpy as np
import pytest

import cablerank
from cablerank import ArgumentError, CablerankError, ConfigurationError, PoseError, RobotFileError

POSE = (0.0, 1.0, 2.0)

# The anchors and attachments of a small valid robot file, six cables.
CABLES = [
    ("[5, 0, 4]", "[1, 0, 0]"),
    ("[0, 5, 4]", "[0, 1, 0]"),
    ("[-5, 0, 4]", "[-1, 0, 0]"),
    ("[0, -5, 4]", "[0, -1, 0]"),
    ("[4, 4, 5]", "[0.5, 0.5, 0.5]"),
    ("[-4, -4, 5]", "[-0.5, -0.5, 0.5]"),
]

SIX = '\nname = "six"\n[platform]\nmass = 2\n' + "".join(
    f"[[cable]]\nanchor = {a}\nattachment = {b}\n" for a, b in CABLES
)


def test_hierarchy() -> None:
    for cls in (RobotFileError, PoseError, ConfigurationError, ArgumentError):
        assert issubclass(cls, CablerankError)
        assert cls.__module__ == "cablerank"
    assert issubclass(CablerankError, Exception)
    assert issubclass(ArgumentError, ValueError)
    assert not issubclass(PoseError, ValueError)


def test_the_good_file_loads(write_robot) -> None:
    assert cablerank.Robot.load(write_robot(SIX)).num_cables == 6


def raises(cls, kind, fn, *words):
    with pytest.raises(cls) as info:
        fn()
    err = info.value
    assert type(err) is cls
    assert err.kind == kind
    for w in words:
        assert w in str(err), (w, str(err))
    return err


@pytest.mark.parametrize(
    "old, new, field, words",
    [
        ("mass = 2", "", "platform.mass", ["missing"]),
        ("anchor = [0, 5, 4]", 'anchor = [0, "five", 4]', "cable[2].anchor[1]", ["a number", '"five"']),
        ("anchor = [0, 5, 4]", "anchor = [0, 5]", "cable[2].anchor", ["3 numbers"]),
        ("mass = 2", "mass = nan", "platform.mass", ["finite"]),
        ("mass = 2", "mass = -1", "platform.mass", ["positive"]),
        ("attachment = [0, -1, 0]", "attachment = [0, -1, inf]", "cable[4].attachment[2]", ["finite"]),
    ],
)
def test_bad_fields_name_the_file_and_field(write_robot, old, new, field, words) -> None:
    assert old in SIX
    path = write_robot(SIX.replace(old, new, 1))
    raises(RobotFileError, "field", lambda: cablerank.Robot.load(path), path, f"`{field}`", *words)


def test_too_few_cables(write_robot) -> None:
    five = SIX[: SIX.rindex("[[cable]]")]
    path = write_robot(five)
    raises(RobotFileError, "too_few_cables", lambda: cablerank.Robot.load(path), path, "at least 6 cables", "found 5")


def test_duplicate_cables(write_robot) -> None:
    path = write_robot(SIX + "[[cable]]\nanchor = [5, 0, 4]\nattachment = [1, 0, 0]\n")
    raises(RobotFileError, "duplicate_cable", lambda: cablerank.Robot.load(path), "cables 1 and 7")


def test_syntax_and_io(write_robot, tmp_path) -> None:
    path = write_robot("[platform\n")
    raises(RobotFileError, "syntax", lambda: cablerank.Robot.load(path), path, "TOML")
    missing = str(tmp_path / "nope.toml")
    raises(RobotFileError, "io", lambda: cablerank.Robot.load(missing), missing, "cannot read")


def test_from_arrays_errors(vectors: dict) -> None:
    a = np.array(vectors["anchors_A"])
    b = np.array(vectors["attachments_B"])
    bad = a.copy()
    bad[2, 1] = np.nan
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(bad, b, mass=1.0), "<robot given in memory>", "`cable[3].anchor[1]`", "finite")
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(a[:, :2], b, mass=1.0), "`anchors`", "shape (8, 2)")
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(a, [["x", 0, 0]] * 8, mass=1.0), "`attachments`", "not an array of numbers")
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(a, b[:7], mass=1.0), "`attachments`", "8 rows", "7 rows")
    raises(RobotFileError, "too_few_cables", lambda: cablerank.Robot.from_arrays(a[:5], b[:5], mass=1.0), "found 5")
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(a, b, mass=0.0), "`platform.mass`")
    # Issue 11: no silent 1 kg.
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(a, b), "`platform.mass`", "required")
    raises(RobotFileError, "field", lambda: cablerank.Robot.from_arrays(a, b, mass=1.0, center_of_mass=(0, 0)), "`platform.center_of_mass`", "2 values")


@pytest.mark.parametrize("pose, words", [((0, 1), ["pose:", "2 values"]), ((0, 1, 2, 3), ["pose:", "4 values"]), ([[0, 1, 2]], ["pose:", "shape (1, 3)"]), ("0,1,2", ["pose:"])])
def test_malformed_pose(robot, pose, words) -> None:
    raises(PoseError, "invalid_pose", lambda: robot.ccs(pose), *words)
    raises(PoseError, "invalid_pose", lambda: robot.rank(pose), *words)


def test_pose_not_finite(robot) -> None:
    err = raises(PoseError, "invalid_pose", lambda: robot.ccs((0, float("nan"), 2)), "finite", "metres")
    assert str(err).startswith("pose:")
    raises(PoseError, "invalid_pose", lambda: robot.ccs(POSE, rpy=(0, float("inf"), 0)), "rpy:", "finite")
    raises(PoseError, "invalid_pose", lambda: robot.ccs(POSE, rpy=(0, 0)), "rpy:", "degrees", "2 values")


def test_pose_outside_the_frame(robot) -> None:
    raises(PoseError, "invalid_pose", lambda: robot.ccs((10, 1, 2)), "outside the frame", "x = 10")
    raises(PoseError, "invalid_pose", lambda: robot.rank((0, 1, 6)), "outside the frame", "z = 6")


def test_not_suspended(robot) -> None:
    # At z = 5 the attachment of cable 2 (z = 0.99753 on the platform) is above its anchor.
    raises(PoseError, "not_suspended", lambda: robot.ccs((0, 0, 5)), "not suspended", "cable 2")


def test_attachment_at_anchor(write_robot) -> None:
    # A_1 = (5, 0, 4) and B_1 = (1, 0, 1): at C = A_1 - B_1 = (4, 0, 3) cable 1 has zero length.
    raised = SIX.replace("attachment = [1, 0, 0]", "attachment = [1, 0, 1]", 1)
    robot = cablerank.Robot.load(write_robot(raised))
    raises(PoseError, "attachment_at_anchor", lambda: robot.ccs((4, 0, 3)), "cable 1", "coincides")


def test_bad_configurations(robot) -> None:
    for cables, words in [
        ([1, 2, 3, 4, 5], ["cables:", "6 cables, 5 given"]),
        ([1, 2, 3, 4, 5, 9], ["cable 9 does not exist", "1 to 8"]),
        ([1, 2, 3, 4, 5, 5], ["cable 5 is listed twice"]),
        ([0, 1, 2, 3, 4, 5], ["cable 0 does not exist"]),
        ([-1, 1, 2, 3, 4, 5], ["cable -1 does not exist"]),
    ]:
        raises(ConfigurationError, "invalid_configuration", lambda: robot.tensions(POSE, cables), *words)
        raises(ConfigurationError, "invalid_configuration", lambda: robot.reach(POSE, cables), *words)


def test_both_front_doors_name_the_cc_argument(robot) -> None:
    # The module function and the Robot method are one function: a bad `cc` is named `cc`
    # by both (the core's quantity is renamed per front door, never left as `cables`).
    for fn in [
        lambda: robot.subcc(POSE, cc=[1, 2, 3]),
        lambda: cablerank.subcc(robot, POSE, cc=[1, 2, 3]),
        lambda: robot.uncertain(POSE, cc=[1, 2, 3]),
        lambda: cablerank.uncertain(robot, POSE, cc=[1, 2, 3]),
    ]:
        err = raises(ConfigurationError, "invalid_configuration", fn, "cc:", "6 cables, 3 given")
        assert "cables:" not in str(err), str(err)


def test_bad_arguments(robot) -> None:
    err = raises(ArgumentError, "invalid_argument", lambda: robot.rank(POSE, tol=-1.0), "tol:", "positive")
    assert isinstance(err, ValueError) and "--tol" not in str(err)
    raises(ArgumentError, "invalid_argument", lambda: robot.rank(POSE, tol=float("nan")), "tol:")
    raises(ArgumentError, "invalid_argument", lambda: robot.rank(POSE, max_radius=0.0), "max_radius:", "positive")
    raises(ArgumentError, "invalid_argument", lambda: robot.rank(POSE, max_boxes=-5), "max_boxes:", "positive")
    raises(ArgumentError, "invalid_argument", lambda: robot.rank(POSE, max_boxes=0), "max_boxes:")
    with pytest.raises(ValueError):
        cablerank.rank(robot, POSE, tol=0.0)


def test_errors_can_be_caught_by_the_base(robot) -> None:
    with pytest.raises(CablerankError):
        robot.ccs((100, 0, 0))


def test_issue11_errors_name_the_keyword_arguments(robot: cablerank.Robot) -> None:
    # subcc and uncertain call the CC `cc=`, not the CLI's `--cc` nor rank's `cables=`.
    for fn in (lambda: robot.subcc(POSE, cc=[1, 2, 3]), lambda: robot.uncertain(POSE, cc=[1, 2, 3])):
        with pytest.raises(ConfigurationError) as info:
            fn()
        msg = str(info.value)
        assert msg.startswith("cc:") and "--cc" not in msg, msg
    # Every option in a message is the keyword argument, not the flag.
    for fn, word in [
        (lambda: robot.rank(POSE, tol=1e300), "tol"),
        (lambda: robot.rank(POSE, max_boxes=0), "max_boxes"),
        (lambda: robot.segments(cablerank.Path.parse("cos(t), sin(t), 2", 0.0, 1.0), max_boxes=0), "max_boxes"),
    ]:
        with pytest.raises(ArgumentError) as info:
            fn()
        msg = str(info.value)
        assert msg.startswith(word) and "--" not in msg, msg


def test_issue11_deep_nesting_is_an_error_not_a_crash() -> None:
    for text in ["(" * 10_000 + "t" + ")" * 10_000, "-" * 100_000 + "t", "sin(" * 20_000 + "t" + ")" * 20_000, "^".join(["t"] * 5_000)]:
        with pytest.raises(CablerankError, match="deep"):
            cablerank.Path.parse(text + ", 0, 2", 0.0, 1.0)


def test_keywords_that_would_be_ignored_are_refused(robot: cablerank.Robot) -> None:
    # Accepted but ignored in some combination (the audit after rank(path, tilt=)): each is
    # refused naming the keyword, before any work.
    lengths = [1.0] * 8
    for kwargs, word in [
        ({"cc": [1, 2, 3, 4, 5, 6]}, "cc"),
        ({"slack": 0.1}, "slack"),
        ({"rpy": (10, 0, 0)}, "rpy"),
    ]:
        raises(ArgumentError, "invalid_argument", lambda: robot.fk(lengths, max_boxes=100, **kwargs), word + ":")
    # rpy centres max_rotation: accepted with it.
    robot.fk(lengths, rpy=(10, 0, 0), max_rotation=0.1, max_boxes=100)
    # fk's keyword is cc (not rank's cables)
    err = raises(ArgumentError, "invalid_argument", lambda: robot.fk(from_pose=POSE), "cc:")
    assert str(err).startswith("cc: from_pose needs cc"), str(err)
    for fn, word in [
        (lambda: robot.subcc(POSE, safe_radius_cap=0.05), "safe_radius_cap:"),
        (lambda: robot.uncertain(path=cablerank.Path.parse("cos(t), sin(t), 2", 0.0, 1.0), cc=[3, 4, 5, 6, 7, 8], max_scale=True), "max_scale:"),
        (lambda: robot.rank(POSE, tilt=0.035, index_only=True), "index_only:"),
        (lambda: robot.rank(POSE, rotation_index=True, tol=1e-6), "tol:"),
        (lambda: robot.rank(POSE, tilt=0.035, max_boxes=100), "max_boxes:"),
        (lambda: robot.rank(POSE, rotation_index=True, max_radius=0.5), "max_radius:"),
    ]:
        err = raises(ArgumentError, "invalid_argument", fn, word)
        assert str(err).startswith(word) and "--" not in str(err), str(err)

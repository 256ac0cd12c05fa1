"""BehaviorTree.CPP's node status: its names and the codes of its ``NodeStatus`` enum
(``basic_types.h``: IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3, SKIPPED 4), as FileLogger2 logs and the
Groot2 publisher send them, and the publisher's code for a node gone IDLE: 10 + the status it left
(``groot2_publisher.cpp``, IDLE_FROM_SUCCESS = 12, ...)."""
from __future__ import annotations

from enum import Enum

IDLE = "IDLE"
RUNNING = "RUNNING"
SUCCESS = "SUCCESS"
FAILURE = "FAILURE"
SKIPPED = "SKIPPED"

#: the names in code order: NAMES[code]
NAMES = (IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED)
CODES = {n: i for i, n in enumerate(NAMES)}
#: a node in one of these has finished (BT.CPP's isStatusCompleted)
COMPLETED = frozenset((SUCCESS, FAILURE))
#: the Groot2 publisher's status buffer says IDLE_FROM + s for a node that went IDLE from status s
IDLE_FROM = 10


def name_of(code: int) -> str:
    """The name of a NodeStatus code; ValueError when there is none."""
    if 0 <= code < len(NAMES):
        return NAMES[code]
    raise ValueError(f"{code} is not a BehaviorTree.CPP node status (0-4: {', '.join(NAMES)})")


def from_groot2(code: int) -> tuple[str, str | None]:
    """(status, last result) of a code in the Groot2 publisher's status buffer: 12 is
    (IDLE, SUCCESS), a node that finished with SUCCESS and was reset; 2 is (SUCCESS, None)."""
    if code >= IDLE_FROM:
        last = name_of(code - IDLE_FROM)
        return IDLE, (None if last == IDLE else last)
    return name_of(code), None


class Status(str, Enum):
    """A node's status as the executor holds it (equal to its name: ``Status.SUCCESS == "SUCCESS"``)."""
    IDLE = "IDLE"
    RUNNING = "RUNNING"
    SUCCESS = "SUCCESS"
    FAILURE = "FAILURE"
    SKIPPED = "SKIPPED"

    def __str__(self) -> str:
        return self.value

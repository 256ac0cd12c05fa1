import pytest

from treewright.bt.palette import NodeModel, Palette, PortModel


@pytest.fixture
def palette():
    return Palette(
        "4",
        [
            NodeModel("MoveTo", "Action", {"x": PortModel("x", "input", "double", required=True), "y": PortModel("y", "input", "double", required=True)}),
            NodeModel("Pick", "Action", {"item": PortModel("item", "input", "std::string", "cube"), "grasp": PortModel("grasp", "output", "std::string")}),
            NodeModel("IsReady", "Condition", {}),
            NodeModel("Count", "Action", {"n": PortModel("n", "input", "int", "1")}),
        ],
    )

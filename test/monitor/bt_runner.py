"""A real BehaviorTree.CPP 4.8 process (behaviortreepy) for the monitor tests: it builds a tree from an
XML file, attaches a Groot2Publisher on PORT and a FileLogger2 writing LOG.btlog, prints
"ready <uid of each node named ...>" and then obeys one command per line on stdin:

  run          tick the tree until it finishes (tick_while_running), print "done STATUS"
  tick         tick it exactly once, print "ticked STATUS"
  swap FILE    destroy logger, publisher and tree; build FILE's tree with a new publisher on the
               same port (a tree that changes while a monitor is connected), print "swapped"
  quit         flush and exit

Leaves: ``Work`` (stateful: RUNNING on its first tick, SUCCESS on the next), ``Fail`` (FAILURE).
Run: python bt_runner.py TREE.xml PORT LOG.btlog
"""
import sys
import time

import behaviortreepy as bt


def build(xml_path, port, log_path):
    f = bt.BehaviorTreeFactory()
    f.register_simple_stateful_action("Work", lambda n: bt.NodeStatus.RUNNING, lambda n: bt.NodeStatus.SUCCESS)
    f.register_simple_action("Fail", lambda n: bt.NodeStatus.FAILURE)
    with open(xml_path) as fh:
        tree = f.create_tree_from_text(fh.read())
    log = bt.FileLogger(tree, log_path) if log_path != "-" else None
    pub = bt.Groot2Publisher(tree, port)
    return f, tree, log, pub


def main():
    xml_path, port, log_path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    state = list(build(xml_path, port, log_path))
    print("ready", flush=True)
    for line in sys.stdin:
        cmd = line.split()
        if not cmd:
            continue
        tree = state[1]
        if cmd[0] == "run":
            st = tree.tick_while_running(5)
            # FileLogger2's writer thread (10 ms cycle) and flush() share the file stream without a lock in
            # BT.CPP 4.8, so a flush while the thread writes can put a block of records in the file twice.
            # Let the thread drain its queue first, then flush once, when it has nothing left to write.
            time.sleep(0.2)
            if state[2] is not None:
                state[2].flush()
            print("done", bt.to_string(st), flush=True)
        elif cmd[0] == "tick":
            st = tree.tick_exactly_once()
            print("ticked", bt.to_string(st), flush=True)
        elif cmd[0] == "swap":
            f, tree, log, pub = state
            state.clear()
            del pub, log, tree, f
            state.extend(build(cmd[1], port, "-"))
            print("swapped", flush=True)
        elif cmd[0] == "quit":
            break
    state.clear()


if __name__ == "__main__":
    main()

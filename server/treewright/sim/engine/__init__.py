"""A tick-exact BehaviorTree.CPP 4 executor (the package; ``treewright.sim.executor`` re-exports its names).

Runs a ``treewright.bt.document.Document`` with BT.CPP 4.x semantics, read from
the BT.CPP 4.10 sources and cross-checked tick by tick against behaviortreepy 0.1.4
(the real BT.CPP 4.8.2 library) in test/sim/test_btcpp_crosscheck.py. Where 4.8
and 4.10 differ the executor follows 4.10: script operator precedence (``10-4-3``
is 3; ``&&`` binds tighter than ``||``), EntryUpdatedDecorator (SkipUnlessUpdated,
WaitValueUpdate) halting its child, TryCatch (new in 4.10). Time is a simulated
``Clock``: Timeout, Delay and Sleep never look at wall time.

Interface (stable; the PyBullet worlds build on it)::

    class Status(str, Enum): IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED  # values = names
    @dataclass class NodeInfo: uid, type, name, path, line, attrs, tree_id
    class Leaf:                       # base class of user leaves, one instance per XML node
        sync = False                  # True: a SyncActionNode (on_start on every tick, never RUNNING)
        def __init__(self, info, ctx)
        def on_start(self) -> Status  # first tick; RUNNING for async work (a bool also works)
        def on_running(self) -> Status
        def on_halted(self) -> None
    class LeafContext: get_input(port), set_output(port, value), now, blackboard, info
    class Clock: now; advance(dt); call_at(t, fn) -> handle; cancel(handle)   # timers fire in advance()
    class Executor(document, leaves, clock=None, tree_id=None, blackboard=None, record=True,
                   max_wakeups=100, enums=None, max_nodes=MAX_TREE_NODES, deadline=None,
                   max_records=None);  Executor.from_text(text, leaves, palette=None, **kw)
        tick_once() -> Status; halt(); run(step=None, dt=0.1, max_time=600.0, cancel=None,
                                          deadline=None) -> RunResult
        trace: list[TraceEvent]; status_changes: list[(time, uid, prev, new)]
        trace_omitted, changes_omitted: how many records max_records left out of the middle
        nodes: list[Node] (uid order); root_blackboard: Blackboard

``leaves`` maps a node name to a factory ``(NodeInfo, LeafContext) -> Leaf`` (a
Leaf subclass is one). A factory may also return a plain callable
``f(ctx) -> Status|bool`` (a synchronous leaf), and a value may be a ``Status``
(a leaf that always returns it). ``scripted_leaf([...])`` and
``function_leaf(f)`` build test leaves.

Errors: ``ExecutorError`` (with the XML line) when the tree cannot be built
(unknown node without factory, unknown port, missing subtree, recursion, bad
script, a ReactiveSequence with more than one AsyncSequence child) or when a node
fails at tick time the way BT.CPP throws (a required port missing, a script
error, wrong child count); ``PortError`` (a subclass) from ``LeafContext``.
``run`` raises ``treewright.cancel.Cancelled`` when ``cancel`` is set (the tree
is halted first).

Bounded: a tree that would instantiate more than ``max_nodes`` nodes (SubTree copies
included, counted before anything is built: see treewright.check.size, BT304) is an
ExecutorError; ``deadline`` (a ``time.perf_counter()`` value) bounds the wall time of
construction and of ``run`` (``WallTimeExceeded``, checked every few hundred nodes built
and before every tick); ``max_records`` keeps the trace and the status changes to their
first and last records (the middle is dropped as the run goes, and counted).

Semantics worth knowing:
- a tick is BT.CPP's ``tickExactlyOnce``; ``run`` re-ticks at once (without
  advancing the clock) while a node asked for a wake-up, as ``tickWhileRunning``
  does (AsyncSequence, SequenceWithMemory, Repeat, RetryUntilSuccessful yield
  after a child that finished in the same tick), at most ``max_wakeups`` times a step;
- preconditions ``_failureIf _successIf _skipIf _while`` are checked in that
  order, the first three only when the node is IDLE (or SKIPPED), ``_while``
  also while RUNNING (false: halt, SKIPPED); postconditions ``_onSuccess`` /
  ``_onFailure`` then ``_post`` run when the node completes, ``_onHalted`` when
  it is halted; a SKIPPED node stays IDLE;
- Timeout halts its running child from a clock timer at the deadline (between two ticks,
  as BT.CPP's timer thread does); the next tick returns FAILURE. Delay and Sleep complete
  on the first tick at or after their deadline; Delay's first tick is always RUNNING;
- ``halt()`` is ``Tree::haltTree``: halts the root, then every node (so every
  ``_onHalted`` script runs), then resets the root;
- trace: one TraceEvent per execution of a node: ``start`` when it left IDLE,
  ``end`` when it completed (SUCCESS/FAILURE), was skipped (SKIPPED, start=end)
  or was halted (status IDLE, halted=True); events still open have end=None.

Layout, after BehaviorTree.CPP's ``src/`` (a module imports only modules above it in this list, and
controls, decorators and leaves do not import each other):

- ``errors``: ExecutorError, PortError, WallTimeExceeded;
- ``blackboard``: Entry, Blackboard (remapping, ``@key``, private keys), ``{key}`` pointers, a
  SubTree's literal remappings (blackboard.cpp);
- ``clock``: the simulated Clock and its timers (TimerQueue);
- ``node``: NodeInfo and Node, the instantiated node: executeTick, pre/post conditions, halting,
  getInput/setOutput (tree_node.cpp);
- ``controls``: Sequence, Fallback and their memory/async/reactive kinds, IfThenElse, WhileDoElse,
  Parallel, ParallelAll, TryCatch, SwitchN (src/controls/);
- ``decorators``: Inverter, Force*, KeepRunningUntilFailure, Repeat, RetryUntilSuccessful, Timeout,
  Delay, RunOnce, Precondition, Loop*, SkipUnlessUpdated, WaitValueUpdate, SubTree (src/decorators/);
- ``leaves``: the leaf interface (Leaf, LeafContext, scripted_leaf, function_leaf), LeafNode (a
  palette or world leaf), and the built-in actions and conditions (src/actions/, src/conditions/);
- ``executor``: Executor: building the tree from the XML, ticking, halting, the trace (bt_factory.cpp,
  xml_parsing.cpp, Tree); ``builtin_nodes()``, the built-in IDs with their categories and the ports
  their classes declare (``provided_ports``, BT.CPP's providedPorts()).
"""

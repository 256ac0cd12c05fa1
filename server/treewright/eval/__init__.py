"""Evaluation: reproduce the BTGenBot paper's tables on Treewright (cells, runner, report).

    treewright eval [--model NAME|PATH]... [--tasks all|ID,...] [--shots 0,1]
                    [--modes raw,fixed,constrained,repair] [--seed N]... -o DIR

See cells.py for the cell files (the contract for resuming and for outside schedulers),
runner.py for how a cell is computed and report.py for the tables.
"""

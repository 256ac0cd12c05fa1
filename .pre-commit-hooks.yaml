# Treewright as a pre-commit hook: checks BehaviorTree.CPP XML trees with the core install only (no model,
# no simulator). In your .pre-commit-config.yaml:
#   - repo: <this repository>
#     rev: <tag or commit>
#     hooks:
#       - id: treewright-check
#         args: [--palette, path/to/your_tree_nodes.xml]   # your nodes and ports (Groot2's TreeNodesModel)
#         files: ^behavior_trees/                          # where your trees are (recommended)
# ROS package manifests, launch files and plugin descriptions are XML too but no trees: skipped by default.
- id: treewright-check
  name: treewright check (BehaviorTree.CPP trees)
  description: Report every problem BehaviorTree.CPP would raise on load, instantiation or tick, with line and column.
  entry: treewright check
  language: python
  types: [xml]
  exclude: (^|/)(package\.xml|[^/]*\.launch\.xml|[^/]*plugins?(_description)?\.xml)$
  require_serial: false

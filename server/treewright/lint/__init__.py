"""Reports of `treewright check` for CI: SARIF 2.1.0 (code scanning) and GitHub workflow annotations.
Each writer takes the findings in the CLI's JSON shape (Diagnostic.to_dict with the file name)."""

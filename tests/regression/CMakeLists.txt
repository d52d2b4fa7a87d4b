# regression tests: added with the cases

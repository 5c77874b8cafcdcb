# expect: :3:2: YAML syntax error: illegal block entry
supports:
	- {x_m: 0}

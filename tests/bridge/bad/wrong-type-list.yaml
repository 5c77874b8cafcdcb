# expect: :3:11: supports must be a list, got a scalar
name: just-a-name
supports: 5

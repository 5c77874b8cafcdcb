# expect: :1:1: file is empty (no YAML content)
# nothing but comments


# expect: :2:1: the file's top level must be a mapping of 'key: value' lines, got a list
- supports
- girder

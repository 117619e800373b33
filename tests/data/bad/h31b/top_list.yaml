# expect: a scene file is a YAML mapping
- medium
- easy

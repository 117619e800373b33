# expect: a scene file is a YAML mapping
42

# expect: a scene file is a YAML mapping
just some words

# expect: not valid YAML
map: |
  ###
 objects: [

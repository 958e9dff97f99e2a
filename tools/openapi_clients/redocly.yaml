# redocly lint config for check.sh: the recommended ruleset, nothing added or turned off.
extends:
  - recommended

"a"
, b

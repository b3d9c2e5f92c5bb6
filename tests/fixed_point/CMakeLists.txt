# fixed_point: exact-arithmetic checks, sweeps against double-precision references with the
# bounds of docs/fixed_point.md, edge values, compile-time goldens and the committed golden of
# sampled outputs (tests/golden/fixed_point_functions.golden). One binary per header.
foreach(t q elementary trig sym3 random golden)
  aibo_test(test_fixed_point_${t} SOURCES test_${t}.cpp LIBS aibo_fixed_point)
endforeach()

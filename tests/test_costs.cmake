# ctest's estimated costs of the longest tests (TEST_INCLUDE_FILES, read after the
# discovered tests): ctest -j starts higher costs first, so that the rest run beside these
# instead of after them. A fresh clone has no cost data of an earlier run (ctest keeps it
# in Testing/Temporary/CTestCostData.txt and uses it after the first run). Seconds on
# 2 cores, measured with `ctest --preset release -j2`. (A name that is not a test is
# ignored here, as ctest reads this file.)
set_tests_properties(GpuRender.EverySceneViewDoubleMatchesTheCpu PROPERTIES COST 140)
set_tests_properties(GpuRender.EverySceneViewFloatMatchesTheCpu PROPERTIES COST 125)

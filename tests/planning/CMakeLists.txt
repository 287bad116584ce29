# Tests of planning (see tests/CMakeLists.txt).

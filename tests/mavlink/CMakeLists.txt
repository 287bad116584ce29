# Tests of mavlink (see tests/CMakeLists.txt).

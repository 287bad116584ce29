# Tests of gnss (see tests/CMakeLists.txt).

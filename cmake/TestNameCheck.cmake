# doctest_discover_tests writes each test case's name into a CMake add_test() call, where a
# square bracket opens or closes a bracket argument. A name with one breaks the generated file
# ("add_test called with incorrect number of arguments"), and CTest then runs no test of that
# suite at all. So such names are refused here, at configure time, with the file and the name.
function(groovenet_check_test_names)
  foreach(source IN LISTS ARGN)
    file(STRINGS "${source}" lines REGEX "TEST_CASE\\(\"")
    foreach(line IN LISTS lines)
      string(REGEX MATCH "TEST_CASE\\(\"[^\"]*\"" name "${line}")
      string(FIND "${name}" "[" open)
      string(FIND "${name}" "]" close)
      if(NOT open EQUAL -1 OR NOT close EQUAL -1)
        message(FATAL_ERROR "${source}: a test name holds a square bracket, which CTest's test discovery cannot register: ${name}")
      endif()
    endforeach()
  endforeach()
endfunction()

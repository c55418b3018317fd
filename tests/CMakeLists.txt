# Tests mirror src/: tests/<module>/ holds the tests of src/<module>/. Each folder registers its own
# GoogleTest executables with ctest, labelled by module.
set(QUATVIEW_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR})

# discovered_test_lists(NAME TARGETS t... [LABELS l...] [ENVIRONMENT v...]): list-valued properties for
# the tests gtest_discover_tests finds in the targets. Its own PROPERTIES flattens lists ("cli;hostile"
# became LABELS cli and a property named hostile; an environment kept its first item), so they are set by
# a file ctest reads after the discovery's, where <target>_TESTS lists each target's tests.
function(discovered_test_lists name)
  cmake_parse_arguments(arg "" "" "TARGETS;LABELS;ENVIRONMENT" ${ARGN})
  set(text "")
  foreach(target IN LISTS arg_TARGETS)
    string(APPEND text "if(${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES")
    if(arg_LABELS)
      string(APPEND text " LABELS [==[${arg_LABELS}]==]")
    endif()
    if(arg_ENVIRONMENT)
      string(APPEND text " ENVIRONMENT [==[${arg_ENVIRONMENT}]==]")
    endif()
    string(APPEND text ")\nendif()\n")
  endforeach()
  set(file "${CMAKE_CURRENT_BINARY_DIR}/${name}_test_lists.cmake")
  file(WRITE "${file}" "${text}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
endfunction()
set(QUATVIEW_SAMPLES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data/khronos CACHE PATH
    "Khronos sample models (tests/data/khronos)")
file(GLOB QUATVIEW_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS QUATVIEW_TEST_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

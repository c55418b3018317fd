# repo: facts about the repository itself (it stands alone).
add_test(NAME repo.stands_alone
         COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stands_alone_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.stands_alone PROPERTIES LABELS repo)

# Module boundaries: a module's headers are on the include path only of code that links it. A file that
# includes gltf/ with only math's include path must not compile (and with gltf's, it must).
add_test(NAME repo.module_headers_need_the_module
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
                 -I${CMAKE_BINARY_DIR}/modules/math ${CMAKE_CURRENT_SOURCE_DIR}/includes_gltf.cpp)
set_tests_properties(repo.module_headers_need_the_module PROPERTIES LABELS repo WILL_FAIL TRUE)
add_test(NAME repo.module_headers_with_the_module
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${CMAKE_BINARY_DIR}/modules/math
                 -I${CMAKE_BINARY_DIR}/modules/gltf -I${CMAKE_BINARY_DIR}/modules/mesh -I${CMAKE_BINARY_DIR}/modules/json
                 -I${CMAKE_BINARY_DIR}/modules/error
                 ${CMAKE_CURRENT_SOURCE_DIR}/includes_gltf.cpp)
set_tests_properties(repo.module_headers_with_the_module PROPERTIES LABELS repo)
# GL belongs to render: no other module includes glad or calls gl*, and glad is linked PRIVATE.
add_test(NAME repo.gl_boundary
         COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/gl_boundary_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.gl_boundary PROPERTIES LABELS repo)
# Inputs are opened once and checked on their descriptor, by src/fileio only (no stream opens elsewhere).
add_test(NAME repo.inputs_through_fileio
         COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/inputs_through_fileio_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.inputs_through_fileio PROPERTIES LABELS repo)
# The README's module table names exactly the modules each src/ folder links.
add_test(NAME repo.module_table
         COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/module_table_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.module_table PROPERTIES LABELS repo)

# json: a small strict parser and a round-tripping writer (std only).
add_library(json json_value.cpp json_parse.cpp json_writer.cpp)
target_include_directories(json PUBLIC ${PROJECT_SOURCE_DIR}/src)

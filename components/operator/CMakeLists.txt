add_library(tether_operator operator.cpp)
target_link_libraries(tether_operator PUBLIC tether_model)
target_include_directories(tether_operator PUBLIC ${PROJECT_SOURCE_DIR}/components)

add_library(tether_slave slave.cpp)
target_link_libraries(tether_slave PUBLIC tether_model)
target_include_directories(tether_slave PUBLIC ${PROJECT_SOURCE_DIR}/components)

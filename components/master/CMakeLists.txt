add_library(tether_master master.cpp)
target_link_libraries(tether_master PUBLIC tether_model)
target_include_directories(tether_master PUBLIC ${PROJECT_SOURCE_DIR}/components)

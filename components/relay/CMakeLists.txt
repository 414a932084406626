add_library(tether_relay relay.cpp relay_faults.cpp)
target_link_libraries(tether_relay PUBLIC tether_model)
target_include_directories(tether_relay PUBLIC ${PROJECT_SOURCE_DIR}/components)

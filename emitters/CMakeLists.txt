add_library(plume_emitters
  rain_block.cpp)
add_library(plume::emitters ALIAS plume_emitters)
target_link_libraries(plume_emitters PUBLIC plume::systems)

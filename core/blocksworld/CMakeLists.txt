# The discrete blocks-world domain in the hybrid model, and its JSON problem loader.
hbf_core_library(blocksworld SOURCES
  BlocksWorldDomain.cpp
  BlocksWorldLoader.cpp
  PUBLIC hbf_planner
  PRIVATE hbf_io
)

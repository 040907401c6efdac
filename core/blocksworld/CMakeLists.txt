# The discrete blocks-world domain in the hybrid model, and its JSON problem loader.
target_sources(hbf_core PRIVATE
  BlocksWorldDomain.cpp
  BlocksWorldLoader.cpp
)

target_sources(hbf_core PRIVATE
  Random.cpp
  Version.cpp
)

target_sources(hbf_core PRIVATE
  Params.cpp
  Random.cpp
  Suggest.cpp
  Version.cpp
)

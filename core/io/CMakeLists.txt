target_sources(hbf_core PRIVATE
  FileIo.cpp
  LocatedError.cpp
  JsonReader.cpp
  JsonValue.cpp
  JsonWriter.cpp
  NumberFormat.cpp
)

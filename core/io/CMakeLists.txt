# Leaf: files (atomic saves), the position-tracking JSON reader and writer, located errors.
hbf_core_library(io SOURCES
  FileIo.cpp
  LocatedError.cpp
  JsonReader.cpp
  JsonValue.cpp
  JsonWriter.cpp
  NumberFormat.cpp
)

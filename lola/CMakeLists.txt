add_library(naokick_lola
  src/frames.cpp
  src/decode.cpp
  src/encode.cpp
  src/frame_reader.cpp
  src/client.cpp
  src/frame_log.cpp
)
add_library(naokick::lola ALIAS naokick_lola)
target_include_directories(naokick_lola PUBLIC include)
target_link_libraries(naokick_lola
  PUBLIC Boost::headers Threads::Threads
  PRIVATE msgpackc-cxx fmt::fmt)

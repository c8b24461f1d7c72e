# handdrive_net: HandDrive over Open Sound Control (UDP): encoding and decoding (pure, liblo does
# the packing), the sender, the receiver's network thread and the network failsafe. Links the
# motion and simulation data types and liblo; no OpenCV, GL or Bullet in its headers.
add_library(handdrive_net
  HostPort.cpp
  OscEncode.cpp
  OscDecode.cpp
  OscSender.cpp
  OscReceiver.cpp
  RemoteControls.cpp
)
target_include_directories(handdrive_net PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_net PUBLIC handdrive_motion handdrive_sim PkgConfig::LIBLO PRIVATE handdrive_warnings)

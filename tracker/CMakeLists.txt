# handdrive_motion: MotionFrame alone, plain data with no dependency, so that the modules that read
# the tracker's output (gestures, network, replay) do not link OpenCV.
add_library(handdrive_motion MotionFrame.cpp)
target_include_directories(handdrive_motion PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_motion PRIVATE handdrive_warnings)

# handdrive_tracker: frames in, motion data out. OpenCV only: no GL, no Bullet.
add_library(handdrive_tracker
  MotionCsv.cpp
  Centroid.cpp
  ChainModel.cpp
  HandShapeClassifier.cpp
  GridMorphology.cpp
  GridResample.cpp
  SkinModel.cpp
  FaceDetector.cpp
  FrameClock.cpp
  SearchWindow.cpp
  PartMeasurement.cpp
  FaceAcquisition.cpp
  StaticBackground.cpp
  FaceTracker.cpp
  BodyAnchors.cpp
  HandAcquisition.cpp
  HandMotion.cpp
  HandTracker.cpp
  HandIdentity.cpp
  Tracker.cpp
  FrameSource.cpp
  OpenCvError.cpp
  TrackerOverlay.cpp
)
target_include_directories(handdrive_tracker PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_tracker
  PUBLIC handdrive_motion opencv_core opencv_imgproc opencv_video
  PRIVATE opencv_objdetect opencv_videoio handdrive_warnings)

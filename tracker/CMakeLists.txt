# handdrive_tracker: frames in, motion data and driving gestures out. OpenCV only: no GL, no Bullet.
add_library(handdrive_tracker
  MotionFrame.cpp
  MotionCsv.cpp
  Centroid.cpp
  ChainModel.cpp
  HandShapeClassifier.cpp
  GridMorphology.cpp
  GridResample.cpp
  SkinModel.cpp
  FaceDetector.cpp
  Tracker.cpp
  FrameSource.cpp
  TrackerOverlay.cpp
)
target_include_directories(handdrive_tracker PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_tracker
  PUBLIC opencv_core opencv_imgproc opencv_video
  PRIVATE opencv_objdetect opencv_videoio handdrive_warnings)

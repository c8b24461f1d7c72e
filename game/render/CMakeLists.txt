# handdrive_render: OpenGL 3.3 core rendering (GLFW windows and headless EGL), glTF assets, HUD.

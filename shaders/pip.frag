#version 330 core
// Picture-in-picture: the camera picture's bytes as they are (already display colours, no gamma).
uniform sampler2D uImage;
in vec2 vUv;
out vec4 fragColor;
void main() { fragColor = vec4(texture(uImage, vUv).rgb, 1.0); }

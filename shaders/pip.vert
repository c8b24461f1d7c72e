#version 330 core
// Picture-in-picture: one quad covering the viewport, made from gl_VertexID (no vertex buffer).
out vec2 vUv;
void main() {
    vec2 p = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));  // triangle strip (0,0) (1,0) (0,1) (1,1)
    vUv = vec2(p.x, 1.0 - p.y);  // the image's rows run top to bottom, GL's v bottom to top
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}

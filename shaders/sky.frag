#version 330 core
// Sky gradient from the horizon (fog colour, so distant geometry melts into it) to the zenith,
// with a sun disc and glow. Below the horizon: a hazy ground colour.
in vec2 vNdc;
uniform mat4 uInvViewProj;  // rotation-only view times projection, inverted
uniform vec3 uSunDir;
uniform vec3 uZenith;
uniform vec3 uHorizon;
uniform vec3 uGround;
out vec4 fragColor;
void main() {
    vec4 far = uInvViewProj * vec4(vNdc, 1.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w);
    float up = dir.y;
    vec3 c = up >= 0.0 ? mix(uHorizon, uZenith, pow(up, 0.55)) : mix(uHorizon, uGround, clamp(-up * 8.0, 0.0, 1.0));
    float s = max(dot(dir, uSunDir), 0.0);
    c += vec3(1.0, 0.9, 0.7) * (pow(s, 900.0) * 6.0 + pow(s, 12.0) * 0.25);
    c = c / (1.0 + c * 0.25);
    fragColor = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}

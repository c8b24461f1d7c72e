#version 330 core
// Sun (directional, shadow-mapped with 3x3 PCF) + hemisphere ambient + Blinn-Phong highlight,
// exponential distance fog towards the horizon colour, then a filmic-ish curve and gamma 2.2.
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
in vec4 vLightClip;

uniform vec4 uBaseColor;        // linear RGBA
uniform vec3 uEmissive;         // linear RGB, added unlit
uniform float uRoughness;       // 0..1
uniform float uMetallic;        // 0..1
uniform int uHasTexture;
uniform sampler2D uBaseTexture; // sRGB-encoded
uniform sampler2D uShadowMap;
uniform int uShadows;

uniform vec3 uCameraPos;
uniform vec3 uSunDir;           // unit vector towards the sun
uniform vec3 uSunColor;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;
uniform vec3 uFogColor;
uniform float uFogDensity;      // 1/m

out vec4 fragColor;

float shadowFactor(vec3 n) {
    if (uShadows == 0) return 1.0;
    vec3 p = vLightClip.xyz / vLightClip.w * 0.5 + 0.5;
    if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
    // Slope-scaled bias keeps grazing surfaces free of acne.
    float bias = max(0.0015 * (1.0 - dot(n, uSunDir)), 0.0004);
    vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
    float lit = 0.0;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y) {
            float d = texture(uShadowMap, p.xy + vec2(x, y) * texel).r;
            lit += (p.z - bias) > d ? 0.0 : 1.0;
        }
    return lit / 9.0;
}

void main() {
    vec4 base = uBaseColor;
    if (uHasTexture != 0) {
        vec4 t = texture(uBaseTexture, vUv);
        base *= vec4(pow(t.rgb, vec3(2.2)), t.a);
    }
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;  // double-sided: glTF files often are
    vec3 v = normalize(uCameraPos - vWorld);

    float ndl = max(dot(n, uSunDir), 0.0);
    float shadow = ndl > 0.0 ? shadowFactor(n) : 0.0;
    vec3 ambient = mix(uGroundAmbient, uSkyAmbient, n.y * 0.5 + 0.5);
    vec3 diffuse = base.rgb * (1.0 - uMetallic * 0.7);
    vec3 h = normalize(uSunDir + v);
    float shininess = mix(256.0, 4.0, clamp(uRoughness, 0.0, 1.0));
    float specStrength = mix(0.04, 0.8, uMetallic) * (1.0 - uRoughness * 0.8);
    float spec = pow(max(dot(n, h), 0.0), shininess) * specStrength * (shininess + 8.0) / 25.0;

    vec3 color = diffuse * ambient + (diffuse * ndl + spec) * uSunColor * shadow + uEmissive;
    // Fresnel-ish sky reflection makes glass and paint read as glossy.
    float fres = pow(1.0 - max(dot(n, v), 0.0), 5.0) * (1.0 - uRoughness);
    color += fres * uSkyAmbient * 0.6;

    float dist = length(uCameraPos - vWorld);
    float fog = 1.0 - exp(-uFogDensity * dist);
    color = mix(color, uFogColor, clamp(fog, 0.0, 1.0));

    color = color / (1.0 + color * 0.25);  // soft shoulder so bright sun does not clip
    fragColor = vec4(pow(color, vec3(1.0 / 2.2)), base.a);
}

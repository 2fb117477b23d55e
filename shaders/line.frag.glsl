#version 330 core
// Flat colour for lines (trails, contact markers): no lighting, no shadow.

in vec4 g_colour;

out vec4 fragColour;

vec3 linearToSrgb(vec3 c);

void main() { fragColour = vec4(linearToSrgb(g_colour.rgb), g_colour.a); }

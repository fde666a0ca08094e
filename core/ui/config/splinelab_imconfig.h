// Our Dear ImGui configuration (IMGUI_USER_CONFIG), applied to every file that
// includes imgui.h, in every build.
#pragma once

// See cmake/Dependencies.cmake: dense scenes need more than 65,536 vertices per draw list.
#define ImDrawIdx unsigned int

// Deprecated names stay out, so we only write the current 1.86 API.
#define IMGUI_DISABLE_OBSOLETE_FUNCTIONS

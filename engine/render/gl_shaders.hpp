#pragma once
// GLSL 3.30 sources of the renderer's programs. All geometry programs read the WorldVertex
// layout of frame_geometry.hpp: 0 position, 1 normal, 2 colour, 3 params, 4 grid.
namespace pushsim::engine::shaders {

inline constexpr int kPosition = 0;
inline constexpr int kNormal = 1;
inline constexpr int kColor = 2;
inline constexpr int kParams = 3;
inline constexpr int kGrid = 4;

extern const char* const kObjectVertex;    ///< bodies, markers, arrows: Blinn-Phong per vertex
extern const char* const kObjectFragment;  ///< copies the interpolated colour
extern const char* const kGhostVertex;     ///< hidden parts of markers, flat and translucent
extern const char* const kReceiverVertex;  ///< ground and walls: flat faces, lit per vertex
extern const char* const kReceiverFragment;  ///< checker grid, fog
extern const char* const kShadowVertex;    ///< casters flattened onto a receiver plane
extern const char* const kShadowFragment;  ///< darkening factor, multiplied into the frame
extern const char* const kSkyVertex;
extern const char* const kSkyFragment;
extern const char* const kTextVertex;
extern const char* const kTextFragment;

}  // namespace pushsim::engine::shaders

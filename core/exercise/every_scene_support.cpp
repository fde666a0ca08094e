// Every scene support, for the programs that grade any demo's exercises
// without linking the demos: naming them all here pulls them all in.
#include "scene_support.hpp"

#include <initializer_list>

namespace splinelab::exercise {

void use_every_scene_support() {
    for (const SceneSupport* support :
         {&curve_scene_support(), &curve_3d_scene_support(), &compare_scene_support(), &animation_scene_support(), &camera_path_scene_support(),
          &inverse_kinematics_scene_support(), &blend_shapes_scene_support(), &skinning_scene_support(),
          &forward_differencing_scene_support(), &surface_scene_support()})
        use_scene_support(*support);
}

}  // namespace splinelab::exercise

// The Dear ImGui overlay: what is showing and how fast, the last failed
// compile's diagnostics, a slider per live parameter, view and quality
// controls. Only this file talks to ImGui.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

#include <sdfc/sdfc.h>

#include "image_output.h"
#include "scene_facts.h"

namespace sdfc::rt {
class VulkanContext;
}

namespace sdfc::view {

class Swapchain;
class Window;

// What the overlay reports; read-only for it.
struct OverlayFacts {
  std::string scene;
  std::string device;
  std::string showing;  // which shader draws the picture
  std::uint64_t generation = 0;
  std::uint64_t compiles = 0;
  bool compiling = false;
  double gpu_ms = -1, frame_ms = 0;  // gpu_ms < 0: not known
  double render_ms = 0, picture_ms = 0, present_ms = 0;  // wall clock: dispatch + wait, to 8 bits, to the window
  std::uint32_t width = 0, height = 0;
  api::Timings timings;
  double pipeline_ms = 0;
  std::string error;     // the last failed compile's diagnostics; "" when the file compiles
  std::string warnings;  // the showing version's warnings
  std::string quality;  // the showing version's knobs (api::Result::quality_summary)
  std::uint32_t exhausted_primary = 0;
  double exhausted_fraction = 0;
  rt::HeatScale heat;
  const std::vector<SceneParameter>* parameters = nullptr;
  const SceneAnimation* animation = nullptr;  // the timeline, when the scene moves
  std::uint32_t frame = 0;                     // the animation's frame showing
  SceneCamera camera;
};

// What the user can change from the overlay; edited in place.
struct OverlayControls {
  std::uint32_t view = 0;
  float render_scale = 1.0f;      // the render's share of the window's pixels per axis
  std::vector<float> parameters;  // by slot, as pushed
  float time = 0;                 // the animation's clock, seconds (the timeline scrubs it)
  bool playing = false;
  // 0: the file's (and the command line's) quality; i > 0: preset quality_presets()[i - 1].
  int quality = 0;
  bool reset_camera = false, frame_scene = false, screenshot = false;  // buttons, one frame each
};

class Overlay {
 public:
  Overlay(const rt::VulkanContext& context, Window& window, Swapchain& swapchain);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // True when ImGui wants the mouse or keyboard (the camera leaves them alone).
  bool wants_mouse() const;
  bool wants_keyboard() const;
  // After a swapchain rebuild.
  void swapchain_changed(const Swapchain& swapchain);

  // Builds this frame's overlay; then record() draws it inside the render pass.
  void build(const OverlayFacts& facts, OverlayControls& controls);
  void record(VkCommandBuffer cmd);

 private:
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
};

}  // namespace sdfc::view

#include "overlay.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "interface.h"
#include "swapchain.h"
#include "vulkan_check.h"
#include "vulkan_context.h"
#include "window.h"

namespace sdfc::view {
namespace {

void check_imgui_vk(VkResult result) {
  if (result != VK_SUCCESS) throw rt::VulkanError("Dear ImGui's Vulkan backend failed", result);
}

void text(const std::string& s) { ImGui::TextUnformatted(s.c_str()); }

// The heat ramp as a bar, labelled with its ends.
void colour_bar(const rt::HeatScale& heat, const char* what) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x, height = 12;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  constexpr int kSegments = 32;
  for (int i = 0; i < kSegments; ++i) {
    const auto a = rt::heat_colour(float(i) / kSegments), b = rt::heat_colour(float(i + 1) / kSegments);
    const float x0 = at.x + width * i / kSegments, x1 = at.x + width * (i + 1) / kSegments;
    draw->AddRectFilledMultiColor({x0, at.y}, {x1, at.y + height}, IM_COL32(a[0], a[1], a[2], 255),
                                  IM_COL32(b[0], b[1], b[2], 255), IM_COL32(b[0], b[1], b[2], 255),
                                  IM_COL32(a[0], a[1], a[2], 255));
  }
  ImGui::Dummy({width, height});
  text(fmt::format("0 .. {:.0f} {} per pixel (mean {:.1f})", heat.max, what, heat.mean));
}

}  // namespace

Overlay::Overlay(const rt::VulkanContext& context, Window& window, Swapchain& swapchain) : device_(context.device()) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true)) throw std::runtime_error("ImGui GLFW backend failed");

  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool_info.maxSets = 8;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_));

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context.instance();
  info.PhysicalDevice = context.physical_device();
  info.Device = context.device();
  info.QueueFamily = context.queue_family();
  info.Queue = context.queue();
  info.DescriptorPool = pool_;
  info.MinImageCount = swapchain.min_image_count();
  info.ImageCount = swapchain.image_count();
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_imgui_vk;
  if (!ImGui_ImplVulkan_Init(&info, swapchain.render_pass())) throw std::runtime_error("ImGui Vulkan backend failed");
  swapchain.submit_once([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
  vkDeviceWaitIdle(device_);
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroyDescriptorPool(device_, pool_, nullptr);
}

bool Overlay::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Overlay::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

void Overlay::swapchain_changed(const Swapchain& swapchain) {
  ImGui_ImplVulkan_SetMinImageCount(swapchain.min_image_count());
}

void Overlay::build(const OverlayFacts& f, OverlayControls& c) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("sdfview", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  text(fmt::format("{}  ({})", f.scene, f.device));
  text(fmt::format("showing: {}, version {}{}", f.showing, f.generation, f.compiling ? "  - compiling..." : ""));
  text(fmt::format("{}x{}   gpu {}   frame {:.1f} ms (render {:.1f}, picture {:.1f}, present {:.1f})", f.width,
                   f.height, f.gpu_ms >= 0 ? fmt::format("{:.2f} ms", f.gpu_ms) : std::string("-"), f.frame_ms,
                   f.render_ms, f.picture_ms, f.present_ms));
  text(fmt::format("compiles started: {}", f.compiles));
  text(fmt::format("compile {:.1f} ms: front end {:.1f}, passes {:.1f}, codegen {:.1f}, glslang {:.1f}, "
                   "spirv-opt {:.1f}, val {:.1f}; pipeline {:.1f}",
                   f.timings.total_ms() + f.pipeline_ms, f.timings.frontend_ms, f.timings.passes_ms,
                   f.timings.codegen_ms, f.timings.glslang_ms, f.timings.spirv_opt_ms, f.timings.spirv_val_ms,
                   f.pipeline_ms));
  if (!f.quality.empty()) text("quality " + f.quality);
  if (f.exhausted_primary > 0)
    ImGui::TextColored({1, 0.6f, 0.2f, 1}, "%s",
                       fmt::format("{} primary rays out of steps ({:.2f} %)", f.exhausted_primary,
                                   100 * f.exhausted_fraction)
                           .c_str());

  if (!f.error.empty()) {
    ImGui::Separator();
    ImGui::TextColored({1, 0.35f, 0.35f, 1}, "the last save does not compile; showing the last good version:");
    text(f.error);
  } else if (!f.warnings.empty()) {
    ImGui::Separator();
    ImGui::TextColored({1, 0.8f, 0.3f, 1}, "%s", f.warnings.c_str());
  }

  ImGui::Separator();
  int view = int(c.view);
  // The names are literals (image_output.cpp), so their data ends in a NUL.
  ImGui::Combo(
      "view (1-6)", &view,
      [](void*, int i, const char** name) {
        *name = rt::view_mode_name(std::uint32_t(i)).data();
        return true;
      },
      nullptr, int(iface::kViewCount));
  c.view = std::uint32_t(view);
  if (rt::is_heat_view(c.view)) colour_bar(f.heat, c.view == iface::kViewSteps ? "march steps" : "evaluations");
  ImGui::SliderFloat("render scale", &c.render_scale, 0.25f, 1.0f, "%.2f");
  // A preset over the file's knobs: a recompile, as after a save.
  static const std::vector<std::string> presets = quality_presets();
  ImGui::Combo(
      "quality", &c.quality,
      [](void*, int i, const char** name) {
        *name = i == 0 ? "as the file says" : presets[std::size_t(i - 1)].c_str();
        return true;
      },
      nullptr, int(presets.size() + 1));

  if (f.animation) {
    ImGui::Separator();
    ImGui::Checkbox("play (space)", &c.playing);
    ImGui::SameLine();
    text(fmt::format("frame {} / {} at {} fps{} (the window keeps {:.0f} fps)", f.frame, f.animation->frames, f.animation->fps,
                     f.animation->loop ? ", looping" : "", f.frame_ms > 0 ? 1000 / f.frame_ms : 0.0));
    // Dragging the timeline pauses: the picture stays where it was let go.
    if (ImGui::SliderFloat("time", &c.time, 0.0f, float(f.animation->duration), "%.3f s")) c.playing = false;
  }
  if (f.parameters && std::ranges::any_of(*f.parameters, [](const SceneParameter& p) { return p.role == "user"; })) {
    ImGui::Separator();
    for (std::size_t i = 0; i < f.parameters->size() && i < c.parameters.size(); ++i) {
      const SceneParameter& p = (*f.parameters)[i];
      if (p.role != "user") continue;  // the clock's: the timeline above
      ImGui::SliderFloat(p.name.c_str(), &c.parameters[i], float(p.min), float(p.max));
    }
  }

  ImGui::Separator();
  c.reset_camera = ImGui::Button("reset camera (R)");
  ImGui::SameLine();
  c.frame_scene = ImGui::Button("frame scene (F)");
  ImGui::SameLine();
  c.screenshot = ImGui::Button("screenshot (P)");
  text(fmt::format("eye {:.3g} {:.3g} {:.3g}   target {:.3g} {:.3g} {:.3g}", f.camera.position.x, f.camera.position.y,
                   f.camera.position.z, f.camera.target.x, f.camera.target.y, f.camera.target.z));
  text("drag: orbit   right/middle drag: pan   wheel: zoom   WASD: fly");
  ImGui::End();
  ImGui::Render();
}

void Overlay::record(VkCommandBuffer cmd) { ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd); }

}  // namespace sdfc::view

// The viewer's window: GLFW, X11, no client API (Vulkan draws into it), and
// the mouse and keys as the viewer reads them each frame.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace sdfc::view {

class Window {
 public:
  // Throws std::runtime_error when there is no display or no Vulkan support.
  Window(const std::string& title, std::uint32_t width, std::uint32_t height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  // The instance extensions a surface of this window needs.
  static std::vector<std::string> required_instance_extensions();
  VkSurfaceKHR create_surface(VkInstance instance) const;

  bool should_close() const;
  void poll_events();
  // In pixels; 0 x 0 while minimized.
  void framebuffer_size(std::uint32_t& width, std::uint32_t& height) const;
  void set_size(std::uint32_t width, std::uint32_t height);
  void set_title(const std::string& title);

  // Input, as of the last poll_events(). Scroll accumulates until taken.
  bool mouse_down(int button) const;
  void cursor(double& x, double& y) const;
  bool key_down(int key) const;
  double take_scroll();
  // Keys pressed since the last call (GLFW key codes), in order.
  std::vector<int> take_key_presses();

 private:
  GLFWwindow* window_ = nullptr;
  double scroll_ = 0;
  std::vector<int> key_presses_;
};

}  // namespace sdfc::view

#include "window.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <fmt/format.h>

namespace sdfc::view {
namespace {

std::string glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

Window* owner(GLFWwindow* window) { return static_cast<Window*>(glfwGetWindowUserPointer(window)); }

}  // namespace

Window::Window(const std::string& title, std::uint32_t width, std::uint32_t height) {
  if (!glfwInit()) throw std::runtime_error("cannot open a window: " + glfw_error());
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window: GLFW finds no Vulkan loader");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string error = glfw_error();
    glfwTerminate();
    throw std::runtime_error("cannot open a window: " + error);
  }
  glfwSetWindowUserPointer(window_, this);
  // Dear ImGui's GLFW backend chains to callbacks installed before it.
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { owner(w)->scroll_ += dy; });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_PRESS) owner(w)->key_presses_.push_back(key);
  });
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::required_instance_extensions() {
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw std::runtime_error("cannot present to a window: " + glfw_error());
  return {names, names + count};
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS) throw std::runtime_error(fmt::format("cannot make a Vulkan surface ({})", int(result)));
  return surface;
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::poll_events() { glfwPollEvents(); }

void Window::framebuffer_size(std::uint32_t& width, std::uint32_t& height) const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  width = std::uint32_t(std::max(w, 0));
  height = std::uint32_t(std::max(h, 0));
}

void Window::set_size(std::uint32_t width, std::uint32_t height) { glfwSetWindowSize(window_, int(width), int(height)); }
void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

bool Window::mouse_down(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }
void Window::cursor(double& x, double& y) const { glfwGetCursorPos(window_, &x, &y); }
bool Window::key_down(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
double Window::take_scroll() { return std::exchange(scroll_, 0.0); }
std::vector<int> Window::take_key_presses() { return std::exchange(key_presses_, {}); }

}  // namespace sdfc::view

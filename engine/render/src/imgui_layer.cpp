#include "skitter/render/imgui_layer.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <cmath>
#include <stdexcept>

#include "imgui_layer_impl.hpp"
#include "impl_access.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/renderer.hpp"
#include "skitter/render/window.hpp"
#include "vk_check.hpp"

namespace skitter::render {

namespace {

// ImGui's backend reports Vulkan results through a plain function pointer.
void check_imgui_result(VkResult result) {
  detail::check(result, "ImGui Vulkan backend");
}

// Loads the frame's colour and keeps it; the image is in COLOR_ATTACHMENT_OPTIMAL before and
// after, which is where the scene's dynamic rendering leaves it and where the renderer's final
// transition expects it.
VkRenderPass create_overlay_render_pass(VkDevice device, VkFormat format) {
  VkAttachmentDescription color{};
  color.format = format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  // The scene's colour writes happen before the overlay blends over them (reads and writes).
  VkSubpassDependency after_scene{};
  after_scene.srcSubpass = VK_SUBPASS_EXTERNAL;
  after_scene.dstSubpass = 0;
  after_scene.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after_scene.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  after_scene.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after_scene.dstAccessMask =
      VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &after_scene;
  VkRenderPass pass = VK_NULL_HANDLE;
  SKITTER_VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
  return pass;
}

}  // namespace

ImGuiLayer::Impl::~Impl() {
  if (d.device) vkDeviceWaitIdle(d.device);
  destroy_framebuffers();
  if (context) {
    ImGui::SetCurrentContext(context);
    if (vulkan_backend) ImGui_ImplVulkan_Shutdown();
    if (glfw_backend) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context);
  }
  if (descriptor_pool) vkDestroyDescriptorPool(d.device, descriptor_pool, nullptr);
  if (render_pass) vkDestroyRenderPass(d.device, render_pass, nullptr);
}

void ImGuiLayer::Impl::destroy_framebuffers() {
  for (CachedFramebuffer& cached : framebuffers)
    vkDestroyFramebuffer(d.device, cached.framebuffer, nullptr);
  framebuffers.clear();
}

VkFramebuffer ImGuiLayer::Impl::framebuffer_for(const detail::AcquiredImage& image) {
  for (const CachedFramebuffer& cached : framebuffers) {
    if (cached.view == image.color_view && cached.extent.width == image.extent.width &&
        cached.extent.height == image.extent.height) {
      return cached.framebuffer;
    }
  }
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = render_pass;
  info.attachmentCount = 1;
  info.pAttachments = &image.color_view;
  info.width = image.extent.width;
  info.height = image.extent.height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  SKITTER_VK_CHECK(vkCreateFramebuffer(d.device, &info, nullptr, &framebuffer));
  framebuffers.push_back({image.color_view, image.extent, framebuffer});
  return framebuffer;
}

void ImGuiLayer::Impl::record(VkCommandBuffer cmd, const detail::AcquiredImage& image,
                              const detail::TargetImpl& target) {
  if (target.generation() != target_generation) {
    // A rebuilt swapchain: the target waited for the GPU before destroying the old image views,
    // so the framebuffers made on them are no longer in use.
    destroy_framebuffers();
    target_generation = target.generation();
  }
  ImGui::SetCurrentContext(context);
  ImDrawData* draw_data = ImGui::GetDrawData();  // null unless ImGui::Render() ran this frame
  if (!draw_data || draw_data->CmdListsCount == 0) return;
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass;
  begin.framebuffer = framebuffer_for(image);
  begin.renderArea = {{0, 0}, image.extent};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(draw_data, cmd);
  vkCmdEndRenderPass(cmd);
}

ImGuiLayer::ImGuiLayer(Renderer& renderer, FrameTarget& target, Window* window)
    : impl_(std::make_unique<Impl>(device_of(renderer))) {
  if (ImGui::GetCurrentContext()) {
    throw std::logic_error("ImGuiLayer: another ImGui context exists; make one layer at a time");
  }
  Impl& l = *impl_;
  Device::Impl& d = l.d;
  l.color_format = detail::impl(target).color_format();
  l.target_generation = detail::impl(target).generation();
  l.render_pass = create_overlay_render_pass(d.device, l.color_format);

  // The font atlas is ImGui's only texture: one combined image sampler set.
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  SKITTER_VK_CHECK(vkCreateDescriptorPool(d.device, &pool, nullptr, &l.descriptor_pool));

  IMGUI_CHECKVERSION();
  l.context = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini beside the executable; layouts start the same
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  if (window) {
    ImGui_ImplGlfw_InitForVulkan(window->native(), false);
    l.glfw_backend = true;
  }

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = d.instance;
  info.PhysicalDevice = d.physical;
  info.Device = d.device;
  info.QueueFamily = d.queue_family;
  info.Queue = d.queue;
  info.DescriptorPool = l.descriptor_pool;
  info.Subpass = 0;
  // The backend cycles ImageCount vertex/index buffers, one per RenderDrawData call. With at most
  // one call per frame and the renderer waiting for frame N - kFramesInFlight before recording
  // frame N, kFramesInFlight buffers are never overwritten while in use.
  info.MinImageCount = Renderer::kFramesInFlight;
  info.ImageCount = Renderer::kFramesInFlight;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_imgui_result;
  ImGui_ImplVulkan_Init(&info, l.render_pass);
  l.vulkan_backend = true;

  d.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  l.framebuffers.reserve(8);  // swapchains have a handful of images
}

ImGuiLayer::~ImGuiLayer() = default;

void ImGuiLayer::new_frame(glm::uvec2 display_size, float delta_seconds) {
  Impl& l = *impl_;
  ImGui::SetCurrentContext(l.context);
  ImGui_ImplVulkan_NewFrame();
  if (l.glfw_backend) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(display_size.x), static_cast<float>(display_size.y));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime =
        std::isfinite(delta_seconds) && delta_seconds > 0.0f ? delta_seconds : 1.0f / 30.0f;
  }
}

bool ImGuiLayer::wants_mouse() const {
  ImGui::SetCurrentContext(impl_->context);
  return ImGui::GetIO().WantCaptureMouse;
}

bool ImGuiLayer::wants_keyboard() const {
  ImGui::SetCurrentContext(impl_->context);
  return ImGui::GetIO().WantCaptureKeyboard;
}

void ImGuiLayer::forward_key(int key, int scancode, int action, int mods) {
  if (!impl_->glfw_backend) return;
  ImGui::SetCurrentContext(impl_->context);
  ImGui_ImplGlfw_KeyCallback(nullptr, key, scancode, action, mods);
}

void ImGuiLayer::forward_char(unsigned int codepoint) {
  if (!impl_->glfw_backend) return;
  ImGui::SetCurrentContext(impl_->context);
  ImGui_ImplGlfw_CharCallback(nullptr, codepoint);
}

void ImGuiLayer::forward_mouse_button(int button, int action, int mods) {
  if (!impl_->glfw_backend) return;
  ImGui::SetCurrentContext(impl_->context);
  ImGui_ImplGlfw_MouseButtonCallback(nullptr, button, action, mods);
}

void ImGuiLayer::forward_scroll(double x_offset, double y_offset) {
  if (!impl_->glfw_backend) return;
  ImGui::SetCurrentContext(impl_->context);
  ImGui_ImplGlfw_ScrollCallback(nullptr, x_offset, y_offset);
}

}  // namespace skitter::render

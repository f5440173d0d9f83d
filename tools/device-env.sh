# Sourced on the GPU machine lent by the `device` tool (no Vulkan loader there):
# installs the carried loader (.gl/*.deb) and the validation layer (.device/*.deb).
# Build the carried binaries here with -DSDFC_STATIC_RUNTIME=ON into .device/bin.
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
mkdir -p /tmp/vvl
for f in .device/*.deb; do dpkg -x "$f" /tmp/vvl; done
export VK_LAYER_PATH=/tmp/vvl/usr/share/vulkan/explicit_layer.d
export LD_LIBRARY_PATH=/tmp/vvl/usr/lib/x86_64-linux-gnu:$PWD/.device/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
if [ -f /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ]; then
  export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
fi

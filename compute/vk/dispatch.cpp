#include "dispatch.h"

#include <atomic>
#include <mutex>
#include <type_traits>

#include "check.h"

namespace svgen::vk {
namespace fn {
#define SVGEN_VK_DEFINE(name) PFN_##name name = nullptr;
SVGEN_VK_GLOBAL_FUNCTIONS(SVGEN_VK_DEFINE)
#undef SVGEN_VK_DEFINE
}  // namespace fn

namespace {

// Whether an entry point is instance-level: its first parameter is a VkInstance or VkPhysicalDevice.
template <class PFN>
struct InstanceLevel;
template <class R, class Handle, class... Args>
struct InstanceLevel<R(VKAPI_PTR*)(Handle, Args...)> {
    static constexpr bool value = std::is_same_v<Handle, VkInstance> || std::is_same_v<Handle, VkPhysicalDevice>;
};

// The registry: a key per live entry, each with a copy of the table of the first context that
// registered it (so the others sharing the key keep a valid table when it goes). Written under
// gMutex; read without a lock (a key is published after its table).
constexpr uint32_t kEntries = 64;
struct Entry {
    std::atomic<const void*> key{nullptr};
    DispatchTable table;
    uint32_t users = 0;  // under gMutex
};
Entry gEntries[kEntries];
std::atomic<uint32_t> gUsed{0};  // entries [0, gUsed) may hold a key
std::mutex gMutex;

const void* keyOf(const void* handle) { return *static_cast<const void* const*>(handle); }

}  // namespace

const DispatchTable& dispatchOf(const void* handle) {
    if (handle) {
        const void* key = keyOf(handle);
        const uint32_t used = gUsed.load(std::memory_order_acquire);
        for (uint32_t i = 0; i < used; ++i)
            if (gEntries[i].key.load(std::memory_order_acquire) == key) return gEntries[i].table;
    }
    throw VulkanError("svgen: a Vulkan call on a handle no live svgen context was made for (destroyed context, or a null handle)");
}

void loadGlobalFunctions(PFN_vkGetInstanceProcAddr gipa) {
    if (!gipa) throw VulkanError("no vkGetInstanceProcAddr given to load Vulkan from");
    std::lock_guard<std::mutex> lock(gMutex);
#define SVGEN_VK_LOAD(name) fn::name = reinterpret_cast<PFN_##name>(gipa(VK_NULL_HANDLE, #name));
    SVGEN_VK_GLOBAL_FUNCTIONS(SVGEN_VK_LOAD)
#undef SVGEN_VK_LOAD
    if (!fn::vkCreateInstance) throw VulkanError("vkGetInstanceProcAddr gave no vkCreateInstance");
}

Dispatch::~Dispatch() { release(); }

void Dispatch::loadInstance(PFN_vkGetInstanceProcAddr gipa, VkInstance instance) {
    if (!gipa || !instance) throw VulkanError("svgen needs an instance and its vkGetInstanceProcAddr");
#define SVGEN_VK_LOAD(name) \
    if constexpr (InstanceLevel<PFN_##name>::value) table_.name = reinterpret_cast<PFN_##name>(gipa(instance, #name));
    SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_LOAD)
#undef SVGEN_VK_LOAD
    // The device-level ones through the instance (the loader's trampolines) until loadDevice.
#define SVGEN_VK_LOAD(name) \
    if constexpr (!InstanceLevel<PFN_##name>::value) table_.name = reinterpret_cast<PFN_##name>(gipa(instance, #name));
    SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_LOAD)
#undef SVGEN_VK_LOAD
    registerKey(keyOf(instance));
}

void Dispatch::loadDevice(PFN_vkGetDeviceProcAddr gdpa, VkDevice device) {
    if (!gdpa) gdpa = table_.vkGetDeviceProcAddr;
    if (!gdpa || !device) throw VulkanError("svgen needs a device and its vkGetDeviceProcAddr");
#define SVGEN_VK_LOAD(name)                                                                   \
    if constexpr (!InstanceLevel<PFN_##name>::value)                                          \
        if (auto p = reinterpret_cast<PFN_##name>(gdpa(device, #name))) table_.name = p;
    SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_LOAD)
#undef SVGEN_VK_LOAD
    registerKey(keyOf(device));
}

void Dispatch::registerPhysicalDevices(const VkPhysicalDevice* devices, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i)
        if (devices[i]) registerKey(keyOf(devices[i]));
}

void Dispatch::registerKey(const void* key) {
    for (uint32_t i = 0; i < keyCount_; ++i)
        if (keys_[i] == key) return;
    if (keyCount_ == keys_.size()) throw VulkanError("svgen: a context's dispatch table serves at most 10 handles' keys");
    std::lock_guard<std::mutex> lock(gMutex);
    const uint32_t used = gUsed.load(std::memory_order_relaxed);
    Entry* free = nullptr;
    for (uint32_t i = 0; i < used; ++i) {
        Entry& e = gEntries[i];
        const void* k = e.key.load(std::memory_order_relaxed);
        if (k == key) {
            ++e.users;
            keys_[keyCount_++] = key;
            return;
        }
        if (!k && !free) free = &e;
    }
    if (!free) {
        if (used == kEntries) throw VulkanError("svgen: too many live contexts' Vulkan handles (64 keys; destroy unused svgen contexts)");
        free = &gEntries[used];
        gUsed.store(used + 1, std::memory_order_release);
    }
    free->table = table_;
    free->users = 1;
    free->key.store(key, std::memory_order_release);
    keys_[keyCount_++] = key;
}

void Dispatch::release() {
    std::lock_guard<std::mutex> lock(gMutex);
    const uint32_t used = gUsed.load(std::memory_order_relaxed);
    for (uint32_t k = 0; k < keyCount_; ++k)
        for (uint32_t i = 0; i < used; ++i) {
            Entry& e = gEntries[i];
            if (e.key.load(std::memory_order_relaxed) != keys_[k]) continue;
            if (--e.users == 0) e.key.store(nullptr, std::memory_order_release);
            break;
        }
    keyCount_ = 0;
}

}  // namespace svgen::vk

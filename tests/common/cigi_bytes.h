// Hand-built CIGI 3.3 host-to-IG datagrams for the tests, written byte by byte at the ICD's
// offsets in either byte order, independent of the codec under test (sim/cigi.h): a
// layout error in the codec then shows as a mismatch instead of cancelling out. (The
// loopback host that sends them is net_fdm_test_util.h's LoopbackSender.)
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace skylit::test::cigi {

class Bytes {
public:
    explicit Bytes(std::endian order = std::endian::big) : order_(order) {}
    std::vector<std::uint8_t> data;

    // Starts a packet of `size` zero bytes with its id and size; returns its offset.
    std::size_t packet(std::uint8_t id, std::size_t size) {
        const std::size_t at = data.size();
        data.resize(at + size, 0);
        data[at] = id;
        data[at + 1] = static_cast<std::uint8_t>(size);
        return at;
    }
    void u8(std::size_t off, std::uint8_t v) { data[off] = v; }
    void u16(std::size_t off, std::uint16_t v) { put(off, v, 2); }
    void u32(std::size_t off, std::uint32_t v) { put(off, v, 4); }
    void f32(std::size_t off, float v) {
        std::uint32_t u;
        std::memcpy(&u, &v, 4);
        put(off, u, 4);
    }
    void f64(std::size_t off, double v) {
        std::uint64_t u;
        std::memcpy(&u, &v, 8);
        put(off, u, 8);
    }

    // IG Control (24 bytes): version 3.3, mode operate, timestamp valid when asked.
    std::size_t igControl(std::uint32_t hostFrame, std::uint32_t timestampTicks, bool timestampValid = true,
                          std::uint8_t igMode = 1) {
        const std::size_t p = packet(1, 24);
        u8(p + 2, 3);
        u8(p + 3, 7);  // database
        u8(p + 4, static_cast<std::uint8_t>((3 << 4) | (timestampValid ? 0x04 : 0) | (igMode & 0x03)));
        u16(p + 6, 0x8000);
        u32(p + 8, hostFrame);
        u32(p + 12, timestampTicks);
        u32(p + 16, hostFrame > 0 ? hostFrame - 1 : 0);
        return p;
    }
    // Entity Control (48 bytes), active, not attached unless asked.
    std::size_t entity(std::uint16_t id, double lat, double lon, double alt, float roll = 0, float pitch = 0,
                       float yaw = 0, std::uint8_t state = 1, bool attached = false, std::uint16_t parent = 0) {
        const std::size_t p = packet(2, 48);
        u16(p + 2, id);
        u8(p + 4, static_cast<std::uint8_t>((state & 0x03) | (attached ? 0x04 : 0)));
        u8(p + 6, 255);
        u16(p + 8, 1234);
        u16(p + 10, parent);
        f32(p + 12, roll);
        f32(p + 16, pitch);
        f32(p + 20, yaw);
        f64(p + 24, lat);
        f64(p + 32, lon);
        f64(p + 40, alt);
        return p;
    }
    // Rate Control (32 bytes) for an entity (not an articulated part).
    std::size_t rate(std::uint16_t id, float x, float y, float z, float roll = 0, float pitch = 0, float yaw = 0,
                     bool local = false) {
        const std::size_t p = packet(8, 32);
        u16(p + 2, id);
        u8(p + 5, local ? 0x02 : 0);
        f32(p + 8, x);
        f32(p + 12, y);
        f32(p + 16, z);
        f32(p + 20, roll);
        f32(p + 24, pitch);
        f32(p + 28, yaw);
        return p;
    }
    // Celestial Sphere Control (16 bytes).
    std::size_t celestial(std::uint8_t hour, std::uint8_t minute, std::uint32_t mmddyyyy, bool dateValid = true) {
        const std::size_t p = packet(9, 16);
        u8(p + 2, hour);
        u8(p + 3, minute);
        u8(p + 4, static_cast<std::uint8_t>(0x03 | (dateValid ? 0x10 : 0)));
        u32(p + 8, mmddyyyy);
        f32(p + 12, 50.0F);
        return p;
    }
    // Atmosphere Control (32 bytes).
    std::size_t atmosphere(float visibilityM, float tempC = 15.0F) {
        const std::size_t p = packet(10, 32);
        u8(p + 2, 1);
        u8(p + 3, 40);
        f32(p + 4, tempC);
        f32(p + 8, visibilityM);
        f32(p + 12, 5.0F);
        f32(p + 16, 0.5F);
        f32(p + 20, 270.0F);
        f32(p + 24, 1013.25F);
        return p;
    }

    // View Control (32 bytes): every offset and angle enabled.
    std::size_t viewControl(std::uint16_t viewId, std::uint16_t entityId, float x, float y, float z, float roll = 0,
                            float pitch = 0, float yaw = 0) {
        const std::size_t p = packet(16, 32);
        u16(p + 2, viewId);
        u8(p + 5, 0x3F);
        u16(p + 6, entityId);
        const float v[] = {x, y, z, roll, pitch, yaw};
        for (std::size_t i = 0; i < 6; ++i) f32(p + 8 + 4 * i, v[i]);
        return p;
    }

    // View Definition (32 bytes): near and the four half-angles enabled (CIGI's signs: left
    // and bottom negative for a view that opens on both sides), far not.
    std::size_t viewDefinition(std::uint16_t viewId, float nearM, float left, float right, float top, float bottom) {
        const std::size_t p = packet(21, 32);
        u16(p + 2, viewId);
        u8(p + 5, 0x3D);  // near 0, left 2, right 3, top 4, bottom 5
        const float v[] = {nearM, 0.0F, left, right, top, bottom};
        for (std::size_t i = 0; i < 6; ++i) f32(p + 8 + 4 * i, v[i]);
        return p;
    }

private:
    void put(std::size_t off, std::uint64_t v, int width) {
        for (int i = 0; i < width; ++i) {
            const int shift = order_ == std::endian::big ? 8 * (width - 1 - i) : 8 * i;
            data[off + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> shift);
        }
    }
    std::endian order_;
};

}  // namespace skylit::test::cigi

#pragma once
// The closed set of RIB requests and what the description (Requests.ri) says of each: its
// category, block pairing, scope, the files its arguments name and the values they may take.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "renderer/rib/RequestIds.h"

namespace ribfarm::rib {

enum class RequestCategory : uint8_t { Option, Attribute, Transform, Primitive, Block, Resource, Texture, Control };
// The kind of surface a primitive with vertex data makes; None for every other request.
enum class PrimitiveFamily : uint8_t { None, Quadric, Polygon, Patch, Nupatch, Subdivision, Points, Curves, Blobby };
// Where a request may come: OutsideWorld before WorldBegin (options), World inside WorldBegin
// or ObjectBegin (primitives), If inside IfBegin.
enum class RequestScope : uint8_t { Any, OutsideWorld, World, If };
enum class BlockRole : uint8_t { None, Opens, Closes };
enum class FileRole : uint8_t { Shader, Archive, TextureRead, TextureMade };

// A positional argument that names a file.
struct FileArgument {
  uint8_t slot;
  FileRole role;
};

// The values a string argument may take; `what` names it in messages.
struct ValueSet {
  uint8_t slot;
  std::string_view what;
  std::span<const std::string_view> values;
  bool emptyAllowed;
};

std::string_view requestName(RequestId id);
std::string_view requestSignature(RequestId id);
std::optional<RequestId> findRequest(std::string_view name);

RequestCategory requestCategory(RequestId id);
PrimitiveFamily primitiveFamily(RequestId id);
RequestScope requestScope(RequestId id);
// True for the geometric primitives with per-vertex data (those of a family).
bool isPrimitive(RequestId id);
// Requests a MotionBegin block may hold.
bool allowedInMotion(RequestId id);

// Blocks: FrameBegin opens one that FrameEnd closes. blockPartner gives the other end.
bool opensBlock(RequestId id);
bool closesBlock(RequestId id);
RequestId blockPartner(RequestId id);

std::span<const FileArgument> fileArguments(RequestId id);
std::span<const ValueSet> valueSets(RequestId id);

}  // namespace ribfarm::rib

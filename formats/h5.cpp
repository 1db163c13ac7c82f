// SPDX-License-Identifier: MIT
// The HDF5 layer: the library (its lock, errors and types), files, groups
// and the tree walk. Attributes: h5_attributes.cpp; datasets: h5_dataset.cpp.
#include "formats/h5.hpp"

#include "common/error.hpp"
#include "formats/h5_detail.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace davn::formats::h5 {

namespace {

// What HDF5's error stack says: the outermost description and, when it
// differs, the innermost one, which names the cause ("can't read data
// (data error detected by Fletcher32 checksum)").
std::string hdf5_reason() {
    std::pair<std::string, std::string> outer_inner;
    H5::Exception::walkErrorStack(
        H5E_WALK_DOWNWARD,
        [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
            auto* out = static_cast<std::pair<std::string, std::string>*>(data);
            if (err->desc != nullptr) {
                (n == 0 ? out->first : out->second) = err->desc;
            }
            return 0;
        },
        &outer_inner);
    auto& [outer, inner] = outer_inner;
    // A failed system call is described with its time, file and buffer
    // ("file write failed: time = ..., error message = 'No space left on
    // device', buf = ..."): only the system's message says why.
    constexpr std::string_view system = "error message = '";
    if (const auto at = inner.find(system); at != std::string::npos) {
        const auto from = at + system.size();
        inner = inner.substr(from, inner.find('\'', from) - from);
    }
    return inner.empty() || inner == outer ? outer : fmt::format("{} ({})", outer, inner);
}

// The reason of this thread's last failed HDF5 call. Kept when it fails:
// by the time an H5::Exception is caught, the H5:: objects destroyed on the
// way have cleared HDF5's error stack.
thread_local std::string t_reason;

// HDF5 calls this where it would print its error stack to stderr.
herr_t keep_reason(hid_t, void*) {
    try {
        t_reason = hdf5_reason();
    } catch (...) {
        t_reason.clear();  // the message says what failed, not why
    }
    return 0;
}

// Every thread's failures go to keep_reason, never to stderr: a thread-safe
// build (Debian's) has an error stack, and its setting, per thread.
void quiet() {
    thread_local const bool done = [] {
        try {
            H5E_auto2_t keep = keep_reason;
            H5::Exception::setAutoPrint(keep, nullptr);
            return true;
        } catch (const H5::Exception&) {
            return false;
        }
    }();
    (void)done;
}

} // namespace

namespace detail {

// Every call into HDF5 holds this lock, so a reader's prefetch thread and a
// writer's thread may share the library: HDF5's C++ API is not thread-safe,
// nor is a C library built without thread safety. Recursive, since the
// wrappers call each other.
std::unique_lock<std::recursive_mutex> lock_library() {
    static std::recursive_mutex m;
    std::unique_lock lock(m);
    quiet();
    return lock;
}

void forget_failure() noexcept {
    t_reason.clear();
    try {
        H5::Exception::clearErrorStack();
    } catch (const H5::Exception&) {
        // Nothing to forget.
    }
}

[[noreturn]] void fail(const std::string& what) {
    const auto reason = std::move(t_reason);
    forget_failure();
    throw Error(reason.empty() ? what : fmt::format("{}: {}", what, reason));
}

// Types made once and kept: never destroyed, since HDF5 may be shut down
// before static objects are.
const H5::StrType& string_type() {
    static const H5::StrType* t = [] {
        auto* s = new H5::StrType(H5::PredType::C_S1, H5T_VARIABLE);
        s->setCset(H5T_CSET_UTF8);
        return s;
    }();
    return *t;
}

// The layout h5py uses for numpy bool, so h5py reads it as bool.
const H5::EnumType& bool_type() {
    static const H5::EnumType* t = [] {
        auto* e = new H5::EnumType(H5::IntType(H5::PredType::NATIVE_INT8));
        std::int8_t f = 0, v = 1;
        e->insert("FALSE", &f);
        e->insert("TRUE", &v);
        return e;
    }();
    return *t;
}

// The type stored in files (fixed little-endian) for each of ours.
const H5::DataType& file_type(Type t) {
    switch (t) {
    case Type::float64: return H5::PredType::IEEE_F64LE;
    case Type::float32: return H5::PredType::IEEE_F32LE;
    case Type::int32: return H5::PredType::STD_I32LE;
    case Type::int64: return H5::PredType::STD_I64LE;
    case Type::uint64: return H5::PredType::STD_U64LE;
    case Type::uint8: return H5::PredType::STD_U8LE;
    case Type::int8: return H5::PredType::STD_I8LE;
    case Type::boolean: return bool_type();
    case Type::string: break;
    }
    return string_type();
}

const H5::DataType& memory_type(Type t) {
    switch (t) {
    case Type::float64: return H5::PredType::NATIVE_DOUBLE;
    case Type::float32: return H5::PredType::NATIVE_FLOAT;
    case Type::int32: return H5::PredType::NATIVE_INT32;
    case Type::int64: return H5::PredType::NATIVE_INT64;
    case Type::uint64: return H5::PredType::NATIVE_UINT64;
    case Type::uint8: return H5::PredType::NATIVE_UINT8;
    case Type::int8: return H5::PredType::NATIVE_INT8;
    case Type::boolean: return bool_type();
    case Type::string: break;
    }
    return string_type();
}

Type classify(const H5::DataType& type, const std::string& where) {
    const auto cls = type.getClass();
    const auto size = type.getSize();
    if (cls == H5T_FLOAT) {
        if (size == 8) return Type::float64;
        if (size == 4) return Type::float32;
    } else if (cls == H5T_INTEGER) {
        const bool is_signed = H5::IntType(type.getId()).getSign() == H5T_SGN_2;
        if (is_signed && size == 4) return Type::int32;
        if (is_signed && size == 8) return Type::int64;
        if (!is_signed && size == 8) return Type::uint64;
        if (!is_signed && size == 1) return Type::uint8;
        if (is_signed && size == 1) return Type::int8;
    } else if (cls == H5T_STRING) {
        return Type::string;
    } else if (cls == H5T_ENUM && size == 1 && H5::EnumType(type.getId()).getNmembers() == 2) {
        return Type::boolean;
    }
    throw Error(fmt::format("unsupported HDF5 type (class {}, {} bytes) in {}", static_cast<int>(cls), size, where));
}

// The extent of `space` into `out`, a buffer the caller may reuse.
void extent(const H5::DataSpace& space, std::vector<hsize_t>& out) {
    out.resize(static_cast<std::size_t>(std::max(space.getSimpleExtentNdims(), 0)));
    if (!out.empty()) {
        space.getSimpleExtentDims(out.data());
    }
}

H5::DataSpace make_space(const std::vector<hsize_t>& dims, const hsize_t* max) {
    return dims.empty() ? H5::DataSpace(H5S_SCALAR) : H5::DataSpace(static_cast<int>(dims.size()), dims.data(), max);
}

std::string join_path(const std::string& where, const std::string& name) {
    if (!name.empty() && name.front() == '/') {
        return where.substr(0, where.find(':')) + ":" + name;
    }
    return where.back() == '/' ? where + name : where + "/" + name;
}

// The pointer array HDF5 writes variable-length strings from.
std::vector<const char*> c_strings(std::span<const std::string> values) {
    std::vector<const char*> ptrs;
    ptrs.reserve(values.size());
    for (const auto& v : values) {
        ptrs.push_back(v.c_str());
    }
    return ptrs;
}

// An object HDF5 fails to close stays open. For a file, HDF5 1.10 has then
// freed it but kept its identifier, and a second close (which the H5::
// object's destructor would try, printing its failure) crashes: such a node
// is kept, never closed again nor destroyed.
bool close_node(Node* node) noexcept {
    try {
        node->close();
        delete node;
        return true;
    } catch (const H5::Exception&) {
        // Kept below.
    }
    try {
        static auto* unclosed = new std::vector<Node*>();
        unclosed->push_back(node);
    } catch (const std::bad_alloc&) {
        // Lost: never closed again either way.
    }
    return false;
}

Node& open_node(const NodePtr& node, const std::string& where) {
    if (!node) {
        throw Error(fmt::format("cannot use {}: it is not open", where.empty() ? "an HDF5 object" : where));
    }
    return *node;
}

void CloseNode::operator()(Node* node) const noexcept {
    const auto lock = lock_library();
    if (!close_node(node)) {
        forget_failure();
    }
}

} // namespace detail

using namespace detail;

// --- types --------------------------------------------------------------------

std::string_view type_name(Type t) noexcept {
    switch (t) {
    case Type::float64: return "float64";
    case Type::float32: return "float32";
    case Type::int32: return "int32";
    case Type::int64: return "int64";
    case Type::uint64: return "uint64";
    case Type::uint8: return "uint8";
    case Type::int8: return "int8";
    case Type::boolean: return "bool";
    case Type::string: return "string";
    }
    return "?";
}

Type type_from_name(std::string_view name) {
    for (Type t : {Type::float64, Type::float32, Type::int32, Type::int64, Type::uint64, Type::uint8, Type::int8,
                   Type::boolean, Type::string}) {
        if (type_name(t) == name) {
            return t;
        }
    }
    throw Error(fmt::format("unknown type name '{}'", name));
}

std::size_t element_size(Type t) noexcept {
    switch (t) {
    case Type::float64:
    case Type::int64:
    case Type::uint64: return 8;
    case Type::float32:
    case Type::int32: return 4;
    case Type::uint8:
    case Type::int8:
    case Type::boolean: return 1;
    case Type::string: return sizeof(char*);
    }
    return 0;
}

// --- groups -------------------------------------------------------------------

namespace {

// A creation property list with object time tracking off, so that the same
// content gives the same bytes (the C++ API has no call for that).
template <typename List> List untimed(List list, const std::string& what) {
    check(H5Pset_obj_track_times(list.getId(), false), what);
    return list;
}

} // namespace

Group Group::create_group(const std::string& name) {
    const auto lock = lock_library();
    const auto w = join_path(m_where, name);
    const auto what = "cannot create group " + w;
    const auto gcpl = untimed(guard(what, [] { return H5::PropList(H5P_GROUP_CREATE); }), what);
    // H5::Group::createGroup takes no creation property list: made through
    // the C API and given to an H5::Group, which takes a reference of its own.
    const hid_t id = check(
        H5Gcreate2(group_of(m_node, m_where).getId(), name.c_str(), H5P_DEFAULT, gcpl.getId(), H5P_DEFAULT), what);
    auto node = guard(what, [&] { return make_node<GroupNode>(H5::Group(id)); });
    check(H5Idec_ref(id), what);
    return Group(std::move(node), w);
}

Group Group::open_group(const std::string& name) const {
    const auto lock = lock_library();
    const auto w = join_path(m_where, name);
    if (!exists(name)) {
        throw Error(fmt::format("missing group {}", w));
    }
    return Group(guard("cannot open group " + w,
                       [&] { return make_node<GroupNode>(group_of(m_node, m_where).openGroup(name)); }),
                 w);
}

bool Group::exists(const std::string& path) const {
    const auto lock = lock_library();
    const auto& g = group_of(m_node, m_where);
    // HDF5 fails to look up a link below a missing intermediate or one that
    // is no group, so walk the path.
    return guard([&] { return "cannot look up " + join_path(m_where, path); }, [&] {
        std::string prefix = path.starts_with('/') ? "/" : "";
        std::size_t pos = prefix.size();
        while (pos <= path.size()) {
            const auto next = path.find('/', pos);
            const auto part = path.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
            if (!part.empty()) {
                prefix += part;
                if (!g.nameExists(prefix) ||
                    (next != std::string::npos && g.childObjType(prefix) != H5O_TYPE_GROUP)) {
                    return false;
                }
                prefix += "/";
            }
            if (next == std::string::npos) {
                break;
            }
            pos = next + 1;
        }
        return true;
    });
}

Dataset Group::create_dataset(const std::string& name, Type type, std::vector<std::uint64_t> dims,
                              const DatasetOptions& options) {
    const auto lock = lock_library();
    const auto w = join_path(m_where, name);
    const auto what = "cannot create dataset " + w;
    std::vector<hsize_t> hd(dims.begin(), dims.end());
    std::vector<hsize_t> maxd = hd;
    if (options.extensible) {
        if (hd.empty()) {
            throw Error(what + ": an extensible dataset needs a rank");
        }
        maxd[0] = H5S_UNLIMITED;
    }
    const bool chunked = !options.chunk.empty();
    if (!chunked && (options.extensible || options.gzip_level > 0 || options.shuffle || options.fletcher32)) {
        throw Error(what + ": filters and extensible datasets need a chunk shape");
    }
    if (chunked && options.chunk.size() != hd.size()) {
        throw Error(fmt::format("{}: chunk rank {} for a dataset of rank {}", what, options.chunk.size(), hd.size()));
    }
    return guard(what, [&] {
        const auto dcpl = untimed(H5::DSetCreatPropList(), what);
        // Writers append whole chunks: no chunk cache, so each chunk is
        // filtered and written by the write call itself (on the writer's
        // thread), not later when the cache evicts it or the file closes.
        const H5::DSetAccPropList dapl;
        if (chunked) {
            const std::vector<hsize_t> chunk(options.chunk.begin(), options.chunk.end());
            dcpl.setChunk(static_cast<int>(chunk.size()), chunk.data());
            if (options.shuffle) dcpl.setShuffle();
            if (options.gzip_level > 0) dcpl.setDeflate(options.gzip_level);
            if (options.fletcher32) dcpl.setFletcher32();
            dapl.setChunkCache(0, 0, 1.0);
        }
        const auto space = make_space(hd, maxd.data());
        return Dataset(
            make_node<DatasetNode>(group_of(m_node, m_where).createDataSet(name, file_type(type), space, dcpl, dapl)),
            w);
    });
}

Dataset Group::open_dataset(const std::string& path) const {
    const auto lock = lock_library();
    const auto w = join_path(m_where, path);
    if (!exists(path)) {
        throw Error(fmt::format("missing dataset {}", w));
    }
    return Dataset(guard("cannot open dataset " + w,
                         [&] { return make_node<DatasetNode>(group_of(m_node, m_where).openDataSet(path)); }),
                   w);
}

std::string dimension_only_name(std::uint64_t size) {
    return fmt::format("{}{:10}", dimension_only_prefix, size);
}

Dataset Group::create_dimension(const std::string& name, std::uint64_t size) {
    const auto lock = lock_library();
    const auto w = join_path(m_where, name);
    const auto what = "cannot create dimension " + w;
    auto ds = guard(what, [&] {
        const auto dcpl = untimed(H5::DSetCreatPropList(), what);
        // Contiguous and allocated late: never written, it has no storage (and
        // reads as its fill value, 0).
        dcpl.setAllocTime(H5D_ALLOC_TIME_LATE);
        const auto space = make_space({size});
        auto& parent = group_of(m_node, m_where);
        return Dataset(make_node<DatasetNode>(parent.createDataSet(name, file_type(Type::float32), space, dcpl)), w);
    });
    ds.make_scale(dimension_only_name(size));
    return ds;
}

Dataset Group::write_strings(const std::string& name, std::span<const std::string> values,
                             const DatasetOptions& options) {
    auto ds = create_dataset(name, Type::string, {values.size()}, options);
    ds.write_strings(values);
    return ds;
}

std::vector<Group::Member> Group::members() const {
    const auto lock = lock_library();
    const auto& g = group_of(m_node, m_where);
    std::vector<Member> out;
    const auto n = guard("cannot list " + m_where, [&] { return g.getNumObjs(); });
    for (hsize_t i = 0; i < n; ++i) {
        auto name = guard("cannot list " + m_where, [&] { return g.getObjnameByIdx(i); });
        const bool is_group = guard("cannot inspect " + join_path(m_where, name),
                                    [&] { return g.childObjType(name) == H5O_TYPE_GROUP; });
        out.push_back({std::move(name), is_group});
    }
    std::sort(out.begin(), out.end(), [](const Member& a, const Member& b) { return a.name < b.name; });
    return out;
}

// --- files --------------------------------------------------------------------

File File::with_root(detail::NodePtr file, const std::filesystem::path& path) {
    File f;
    f.m_path = path;
    f.m_file = std::move(file);
    const auto name = path.string();
    auto& h5file = static_cast<FileNode&>(*f.m_file).file;
    f.m_root = Group(guard(fmt::format("cannot open {}:/", name),
                           [&] { return make_node<GroupNode>(h5file.openGroup("/")); }),
                     name + ":/");
    return f;
}

File File::create(const std::filesystem::path& path) {
    const auto lock = lock_library();
    const auto name = path.string();
    const auto what = fmt::format("cannot create '{}'", name);
    const auto fcpl = untimed(guard(what, [] { return H5::FileCreatPropList(); }), what);
    // Fixed bounds, so the format does not follow the library's defaults; and
    // 1.10's format, whose metadata (superblock, object headers, chunk
    // indexes) all carry checksums: damage to them is an error, not a wrong
    // read.
    const auto fapl = guard("cannot set library version bounds", [] {
        H5::FileAccPropList l;
        l.setLibverBounds(H5F_LIBVER_V110, H5F_LIBVER_V110);
        return l;
    });
    return with_root(guard(what, [&] { return make_node<FileNode>(H5::H5File(name, H5F_ACC_TRUNC, fcpl, fapl)); }),
                     path);
}

bool is_hdf5(const std::filesystem::path& path) {
    const auto lock = lock_library();
    try {
        return H5::H5File::isHdf5(path.string());
    } catch (const H5::Exception&) {
        // A file HDF5 cannot even look into (a folder, no permission) is not
        // one it reads.
        forget_failure();
        return false;
    }
}

File File::open_with(const std::filesystem::path& path, bool for_update) {
    const auto lock = lock_library();
    const auto name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw Error(fmt::format("cannot open '{}': no such file", name));
    }
    if (!is_hdf5(path)) {
        throw Error(fmt::format("cannot open '{}': not an HDF5 file", name));
    }
    const unsigned flags = for_update ? H5F_ACC_RDWR : H5F_ACC_RDONLY;
    return with_root(guard(fmt::format("cannot open '{}'", name),
                           [&] { return make_node<FileNode>(H5::H5File(name, flags)); }),
                     path);
}

File File::open(const std::filesystem::path& path) { return open_with(path, false); }

File File::open_for_update(const std::filesystem::path& path) { return open_with(path, true); }

void File::close() {
    const auto lock = lock_library();
    if (!m_file) {
        return;
    }
    m_root = Group();
    guard(fmt::format("cannot flush '{}'", m_path.string()),
          [&] { static_cast<FileNode&>(*m_file).file.flush(H5F_SCOPE_GLOBAL); });
    if (!close_node(m_file.release())) {
        fail(fmt::format("cannot close {}", m_path.string()));
    }
}

// --- the tree -----------------------------------------------------------------

void visit(const Group& root, const std::function<void(const std::string&, const Group&)>& on_group,
           const std::function<void(const std::string&, const Dataset&)>& on_dataset) {
    const std::function<void(const Group&, const std::string&)> walk = [&](const Group& g, const std::string& path) {
        for (const auto& m : g.members()) {
            const auto p = (path == "/" ? "/" : path + "/") + m.name;
            if (m.is_group) {
                const auto child = g.open_group(m.name);
                on_group(p, child);
                walk(child, p);
            } else {
                on_dataset(p, g.open_dataset(m.name));
            }
        }
    };
    walk(root, "/");
}

std::vector<std::string> dataset_paths(const Group& root) {
    std::vector<std::string> out;
    visit(root, [](const std::string&, const Group&) {}, [&](const std::string& p, const Dataset&) { out.push_back(p); });
    return out;
}

} // namespace davn::formats::h5

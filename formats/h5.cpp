// SPDX-License-Identifier: MIT
#include "formats/h5.hpp"

#include "common/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <numeric>

namespace davn::formats::h5 {

namespace {

// HDF5 prints its error stack to stderr by default; we report errors
// ourselves. A thread-safe build (Debian's) keeps that setting per thread.
void quiet() {
    thread_local const bool done = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
    (void)done;
}

// Every call into HDF5 holds this lock, so a reader's prefetch thread and a
// writer's thread may share a library built without thread safety too.
// Recursive, since the wrappers call each other.
std::unique_lock<std::recursive_mutex> lock_library() {
    static std::recursive_mutex m;
    std::unique_lock lock(m);
    quiet();
    return lock;
}

// What HDF5's error stack says: the outermost description and, when it
// differs, the innermost one, which names the cause ("can't read data
// (data error detected by Fletcher32 checksum)").
std::string hdf5_reason() {
    std::pair<std::string, std::string> outer_inner;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_DOWNWARD,
        [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
            auto* out = static_cast<std::pair<std::string, std::string>*>(data);
            if (err->desc != nullptr) {
                (n == 0 ? out->first : out->second) = err->desc;
            }
            return 0;
        },
        &outer_inner);
    H5Eclear2(H5E_DEFAULT);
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

[[noreturn]] void fail(const std::string& what) {
    const auto reason = hdf5_reason();
    throw Error(reason.empty() ? what : fmt::format("{}: {}", what, reason));
}

Id check(Id id, const std::string& what) {
    if (id < 0) {
        fail(what);
    }
    return id;
}

void check(herr_t rc, const std::string& what) {
    if (rc < 0) {
        fail(what);
    }
}

// Closes whichever kind of object `id` is.
herr_t close_any(Id id) {
    switch (H5Iget_type(id)) {
    case H5I_FILE: return H5Fclose(id);
    case H5I_GROUP: return H5Gclose(id);
    case H5I_DATASET: return H5Dclose(id);
    case H5I_ATTR: return H5Aclose(id);
    case H5I_DATATYPE: return H5Tclose(id);
    case H5I_DATASPACE: return H5Sclose(id);
    case H5I_GENPROP_LST: return H5Pclose(id);
    default: return -1;
    }
}

// Short-lived identifiers (types, spaces, property lists) inside one call.
struct Temp {
    Id id;
    explicit Temp(Id i) : id(i) {}
    ~Temp() {
        if (id >= 0) {
            close_any(id);
        }
    }
    Temp(const Temp&) = delete;
    Temp& operator=(const Temp&) = delete;
    operator Id() const noexcept { return id; }
};

Id string_type() {
    const Id t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
}

Id bool_type() {
    // The layout h5py uses for numpy bool, so h5py reads it as bool.
    const Id t = H5Tenum_create(H5T_NATIVE_INT8);
    const std::int8_t f = 0;
    const std::int8_t v = 1;
    H5Tenum_insert(t, "FALSE", &f);
    H5Tenum_insert(t, "TRUE", &v);
    return t;
}

// The type stored in files (fixed little-endian) for each of ours.
Id file_type(Type t) {
    switch (t) {
    case Type::float64: return H5Tcopy(H5T_IEEE_F64LE);
    case Type::float32: return H5Tcopy(H5T_IEEE_F32LE);
    case Type::int32: return H5Tcopy(H5T_STD_I32LE);
    case Type::int64: return H5Tcopy(H5T_STD_I64LE);
    case Type::uint64: return H5Tcopy(H5T_STD_U64LE);
    case Type::uint8: return H5Tcopy(H5T_STD_U8LE);
    case Type::int8: return H5Tcopy(H5T_STD_I8LE);
    case Type::boolean: return bool_type();
    case Type::string: return string_type();
    }
    return -1;
}

Id memory_type(Type t) {
    switch (t) {
    case Type::float64: return H5Tcopy(H5T_NATIVE_DOUBLE);
    case Type::float32: return H5Tcopy(H5T_NATIVE_FLOAT);
    case Type::int32: return H5Tcopy(H5T_NATIVE_INT32);
    case Type::int64: return H5Tcopy(H5T_NATIVE_INT64);
    case Type::uint64: return H5Tcopy(H5T_NATIVE_UINT64);
    case Type::uint8: return H5Tcopy(H5T_NATIVE_UINT8);
    case Type::int8: return H5Tcopy(H5T_NATIVE_INT8);
    case Type::boolean: return bool_type();
    case Type::string: return string_type();
    }
    return -1;
}

Type classify(Id type, const std::string& where) {
    const auto cls = H5Tget_class(type);
    const auto size = H5Tget_size(type);
    if (cls == H5T_FLOAT) {
        if (size == 8) return Type::float64;
        if (size == 4) return Type::float32;
    } else if (cls == H5T_INTEGER) {
        const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
        if (is_signed && size == 4) return Type::int32;
        if (is_signed && size == 8) return Type::int64;
        if (!is_signed && size == 8) return Type::uint64;
        if (!is_signed && size == 1) return Type::uint8;
        if (is_signed && size == 1) return Type::int8;
    } else if (cls == H5T_STRING) {
        return Type::string;
    } else if (cls == H5T_ENUM && size == 1 && H5Tget_nmembers(type) == 2) {
        return Type::boolean;
    }
    throw Error(fmt::format("unsupported HDF5 type (class {}, {} bytes) in {}", static_cast<int>(cls), size, where));
}

std::vector<std::uint64_t> space_dims(Id space) {
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank > 0) {
        H5Sget_simple_extent_dims(space, d.data(), nullptr);
    }
    return {d.begin(), d.end()};
}

std::string join_path(const std::string& where, const std::string& name) {
    if (!name.empty() && name.front() == '/') {
        const auto colon = where.find(':');
        return where.substr(0, colon) + ":" + name;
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

// Reads any attribute or dataset of string type into `out`.
template <typename Reader>
std::vector<std::string> read_vlen_strings(std::size_t n, Reader&& reader) {
    std::vector<char*> ptrs(n, nullptr);
    Temp mt(string_type());
    reader(mt.id, ptrs.data());
    std::vector<std::string> out;
    out.reserve(n);
    for (char* p : ptrs) {
        out.emplace_back(p != nullptr ? p : "");
    }
    // Frees the library-allocated strings.
    for (char* p : ptrs) {
        H5free_memory(p);
    }
    return out;
}

} // namespace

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

// --- Handle -----------------------------------------------------------------

namespace detail {

Handle::~Handle() {
    const auto lock = lock_library();
    if (m_id >= 0) {
        close_any(m_id);
    }
}

Handle::Handle(Handle&& o) noexcept : m_id(o.m_id), m_where(std::move(o.m_where)) { o.m_id = -1; }

Handle& Handle::operator=(Handle&& o) noexcept {
    const auto lock = lock_library();
    if (this != &o) {
        if (m_id >= 0) {
            close_any(m_id);
        }
        m_id = o.m_id;
        m_where = std::move(o.m_where);
        o.m_id = -1;
    }
    return *this;
}

void Handle::close() {
    const auto lock = lock_library();
    if (m_id >= 0) {
        const Id id = m_id;
        m_id = -1;
        check(close_any(id), fmt::format("cannot close {}", m_where));
    }
}

} // namespace detail

// --- attributes ---------------------------------------------------------------

namespace {

// Attribute `name` of type `stored`, from values of type `held`.
void write_attribute(Id obj, const std::string& where, const std::string& name, Type stored, Type held,
                     const std::vector<hsize_t>& dims, const void* data) {
    if (H5Aexists(obj, name.c_str()) > 0) {
        check(H5Adelete(obj, name.c_str()), fmt::format("cannot replace attribute '{}' of {}", name, where));
    }
    Temp space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
    Temp ft(file_type(stored));
    Temp mt(memory_type(held));
    Temp attr(check(H5Acreate2(obj, name.c_str(), ft, space, H5P_DEFAULT, H5P_DEFAULT),
                    fmt::format("cannot create attribute '{}' of {}", name, where)));
    // An empty list has no buffer, but H5Awrite refuses a null one.
    const std::uint64_t dummy = 0;
    check(H5Awrite(attr, mt, data != nullptr ? data : &dummy),
          fmt::format("cannot write attribute '{}' of {}", name, where));
}

void write_attribute(Id obj, const std::string& where, const std::string& name, Type t,
                     const std::vector<hsize_t>& dims, const void* data) {
    write_attribute(obj, where, name, t, t, dims, data);
}

} // namespace

void Object::set_attr(const std::string& name, std::string_view value) {
    const auto lock = lock_library();
    const std::string copy(value);
    const char* p = copy.c_str();
    write_attribute(id(), where(), name, Type::string, {}, &p);
}

void Object::set_attr(const std::string& name, double value) {
    const auto lock = lock_library();
    write_attribute(id(), where(), name, Type::float64, {}, &value);
}

void Object::set_attr(const std::string& name, std::int64_t value) {
    const auto lock = lock_library();
    write_attribute(id(), where(), name, Type::int64, {}, &value);
}

void Object::set_attr(const std::string& name, std::uint64_t value) {
    const auto lock = lock_library();
    write_attribute(id(), where(), name, Type::uint64, {}, &value);
}

void Object::set_attr(const std::string& name, bool value) {
    const auto lock = lock_library();
    const std::uint8_t v = value ? 1 : 0;
    write_attribute(id(), where(), name, Type::boolean, {}, &v);
}

void Object::set_attr(const std::string& name, std::span<const std::string> values) {
    const auto lock = lock_library();
    const auto ptrs = c_strings(values);
    write_attribute(id(), where(), name, Type::string, {values.size()}, ptrs.data());
}

void Object::set_attr(const std::string& name, std::span<const double> values) {
    const auto lock = lock_library();
    write_attribute(id(), where(), name, Type::float64, {values.size()}, values.data());
}

void Object::set_attr(const std::string& name, std::span<const std::int8_t> values) {
    const auto lock = lock_library();
    write_attribute(id(), where(), name, Type::int8, {values.size()}, values.data());
}

void Object::set_flag(const std::string& name, bool value) {
    const auto lock = lock_library();
    const std::int8_t v = value ? 1 : 0;
    write_attribute(id(), where(), name, Type::int8, {}, &v);
}

void Object::set_attr(const std::string& name, const AttributeValue& value) {
    const auto lock = lock_library();
    const std::vector<hsize_t> dims(value.dims.begin(), value.dims.end());
    // Numbers as attr() holds them: float64 (exact for a float32 read), and
    // int64 (uint64 bit for bit), which HDF5 converts back exactly.
    if (value.type == Type::string) {
        write_attribute(id(), where(), name, Type::string, dims, c_strings(value.strings).data());
    } else if (value.type == Type::float64 || value.type == Type::float32) {
        write_attribute(id(), where(), name, value.type, Type::float64, dims, value.numbers.data());
    } else if (value.type == Type::boolean) {
        const std::vector<std::uint8_t> flags(value.integers.begin(), value.integers.end());
        write_attribute(id(), where(), name, Type::boolean, dims, flags.data());
    } else {
        write_attribute(id(), where(), name, value.type, value.type == Type::uint64 ? Type::uint64 : Type::int64,
                        dims, value.integers.data());
    }
}

bool Object::has_attr(const std::string& name) const {
    const auto lock = lock_library();
    return H5Aexists(id(), name.c_str()) > 0;
}

std::vector<std::string> Object::attr_names() const {
    const auto lock = lock_library();
    std::vector<std::string> names;
    H5O_info_t info{};
    check(H5Oget_info2(id(), &info, H5O_INFO_NUM_ATTRS), fmt::format("cannot list attributes of {}", where()));
    for (hsize_t i = 0; i < info.num_attrs; ++i) {
        const auto len = H5Aget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        std::string n(static_cast<std::size_t>(std::max<ssize_t>(len, 0)), '\0');
        H5Aget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, n.data(), n.size() + 1, H5P_DEFAULT);
        names.push_back(std::move(n));
    }
    std::sort(names.begin(), names.end());
    return names;
}

AttributeValue Object::attr(const std::string& name) const {
    const auto lock = lock_library();
    const auto what = fmt::format("attribute '{}' of {}", name, where());
    if (!has_attr(name)) {
        throw Error(fmt::format("missing {}", what));
    }
    Temp a(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "cannot open " + what));
    Temp ft(H5Aget_type(a));
    Temp space(H5Aget_space(a));
    AttributeValue v;
    v.type = classify(ft, what);
    v.dims = space_dims(space);
    const auto n = static_cast<std::size_t>(std::max<hssize_t>(H5Sget_simple_extent_npoints(space), 0));
    if (n == 0) {
        return v;  // an empty list: nothing to read (and H5Aread refuses a null buffer)
    }
    switch (v.type) {
    case Type::string:
        v.strings = read_vlen_strings(n, [&](Id mt, char** buf) {
            if (H5Tis_variable_str(ft) > 0) {
                check(H5Aread(a, mt, buf), "cannot read " + what);
            } else {
                // Fixed-length strings (written by other tools).
                const auto size = H5Tget_size(ft);
                std::vector<char> raw(n * size + 1, '\0');
                Temp fixed(H5Tcopy(ft));
                check(H5Aread(a, fixed, raw.data()), "cannot read " + what);
                for (std::size_t i = 0; i < n; ++i) {
                    std::string s(raw.data() + i * size, strnlen(raw.data() + i * size, size));
                    buf[i] = static_cast<char*>(H5allocate_memory(s.size() + 1, false));
                    std::memcpy(buf[i], s.c_str(), s.size() + 1);
                }
            }
        });
        break;
    case Type::float64:
    case Type::float32:
        v.numbers.resize(n);
        check(H5Aread(a, H5T_NATIVE_DOUBLE, v.numbers.data()), "cannot read " + what);
        break;
    case Type::boolean: {
        std::vector<std::uint8_t> raw(n);
        Temp mt(bool_type());
        check(H5Aread(a, mt, raw.data()), "cannot read " + what);
        v.integers.assign(raw.begin(), raw.end());
        v.numbers.assign(raw.begin(), raw.end());
        break;
    }
    default:
        v.integers.resize(n);
        check(H5Aread(a, v.type == Type::uint64 ? H5T_NATIVE_UINT64 : H5T_NATIVE_INT64, v.integers.data()),
              "cannot read " + what);
        v.numbers.assign(v.integers.begin(), v.integers.end());
        break;
    }
    return v;
}

std::string Object::attr_string(const std::string& name) const {
    auto v = attr(name);
    if (v.type != Type::string || v.strings.size() != 1 || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a string", name, where()));
    }
    return v.strings.front();
}

std::vector<std::string> Object::attr_strings(const std::string& name) const {
    auto v = attr(name);
    if (v.type != Type::string) {
        throw Error(fmt::format("attribute '{}' of {} is not a list of strings", name, where()));
    }
    return v.strings;
}

double Object::attr_double(const std::string& name) const {
    auto v = attr(name);
    if (v.numbers.size() != 1) {
        throw Error(fmt::format("attribute '{}' of {} is not a number", name, where()));
    }
    return v.numbers.front();
}

std::int64_t Object::attr_int(const std::string& name) const {
    auto v = attr(name);
    if (v.integers.size() != 1) {
        throw Error(fmt::format("attribute '{}' of {} is not an integer", name, where()));
    }
    return v.integers.front();
}

void Object::read_attr(const std::string& name, std::string& out) const { out = attr_string(name); }

void Object::read_attr(const std::string& name, std::vector<std::string>& out) const {
    const auto v = attr(name);
    if (v.type != Type::string || v.dims.size() != 1) {
        throw Error(fmt::format("attribute '{}' of {} is not a list of strings", name, where()));
    }
    out = v.strings;
}

void Object::read_attr(const std::string& name, double& out) const {
    const auto v = attr(name);
    if ((v.type != Type::float64 && v.type != Type::float32) || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a number", name, where()));
    }
    out = v.numbers.front();
}

void Object::read_attr(const std::string& name, std::int64_t& out) const {
    const auto v = attr(name);
    if ((v.type != Type::int64 && v.type != Type::int32) || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a signed integer", name, where()));
    }
    out = v.integers.front();
}

void Object::read_attr(const std::string& name, std::uint64_t& out) const {
    const auto v = attr(name);
    if (v.type != Type::uint64 || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not an unsigned integer", name, where()));
    }
    out = static_cast<std::uint64_t>(v.integers.front());
}

void Object::read_attr(const std::string& name, bool& out) const {
    const auto v = attr(name);
    if (v.type != Type::boolean || !v.dims.empty()) {
        throw Error(fmt::format("attribute '{}' of {} is not a boolean", name, where()));
    }
    out = v.integers.front() != 0;
}

void Object::read_flag(const std::string& name, bool& out) const {
    const auto v = attr(name);
    if (v.type != Type::int8 || !v.dims.empty() || (v.integers.front() != 0 && v.integers.front() != 1)) {
        throw Error(fmt::format("attribute '{}' of {} is not a flag (int8 0 or 1)", name, where()));
    }
    out = v.integers.front() != 0;
}

// --- datasets -----------------------------------------------------------------

Type Dataset::type() const {
    const auto lock = lock_library();
    Temp ft(H5Dget_type(id()));
    return classify(ft, where());
}

std::vector<std::uint64_t> Dataset::dims() const {
    const auto lock = lock_library();
    Temp space(check(H5Dget_space(id()), "cannot get the shape of " + where()));
    return space_dims(space);
}

std::uint64_t Dataset::size() const {
    const auto d = dims();
    return std::accumulate(d.begin(), d.end(), std::uint64_t{1}, std::multiplies<>());
}

std::uint64_t Dataset::row_size() const {
    const auto d = dims();
    return std::accumulate(d.begin() + (d.empty() ? 0 : 1), d.end(), std::uint64_t{1}, std::multiplies<>());
}

std::string Dataset::filters() const {
    const auto lock = lock_library();
    Temp dcpl(H5Dget_create_plist(id()));
    std::string out;
    const int n = H5Pget_nfilters(dcpl);
    for (int i = 0; i < n; ++i) {
        unsigned flags = 0;
        std::size_t nvals = 4;
        unsigned vals[4] = {};
        char name[64] = {};
        const auto f = H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &nvals, vals, sizeof name, name, nullptr);
        if (!out.empty()) {
            out += ",";
        }
        if (f == H5Z_FILTER_DEFLATE) {
            out += fmt::format("deflate({})", nvals > 0 ? vals[0] : 0);
        } else if (f == H5Z_FILTER_SHUFFLE) {
            out += "shuffle";
        } else if (f == H5Z_FILTER_FLETCHER32) {
            out += "fletcher32";
        } else {
            out += name;
        }
    }
    return out;
}

void Dataset::append_raw(Type t, const void* data, std::size_t n) {
    const auto lock = lock_library();
    const auto what = "cannot append to " + where();
    auto d = dims();
    if (d.empty()) {
        throw Error(what + ": scalar dataset");
    }
    const auto row = row_size();
    if (row == 0 || n % row != 0) {
        throw Error(fmt::format("{}: {} values are not whole rows of {}", what, n, row));
    }
    const hsize_t rows = n / row;
    if (rows == 0) {
        return;
    }
    std::vector<hsize_t> hd(d.begin(), d.end());
    const hsize_t start0 = hd[0];
    hd[0] += rows;
    check(H5Dset_extent(id(), hd.data()), what);
    Temp fspace(H5Dget_space(id()));
    std::vector<hsize_t> start(hd.size(), 0);
    std::vector<hsize_t> count(hd.begin(), hd.end());
    start[0] = start0;
    count[0] = rows;
    check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), what);
    Temp mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
    Temp mt(memory_type(t));
    check(H5Dwrite(id(), mt, mspace, fspace, H5P_DEFAULT, data), what);
}

void Dataset::write_raw(Type t, const void* data, std::size_t n) {
    const auto lock = lock_library();
    const auto what = "cannot write " + where();
    if (n != size()) {
        throw Error(fmt::format("{}: {} values for a dataset of {}", what, n, size()));
    }
    Temp mt(memory_type(t));
    check(H5Dwrite(id(), mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
}

void Dataset::append_strings(std::span<const std::string> values) {
    const auto ptrs = c_strings(values);
    append_raw(Type::string, ptrs.data(), ptrs.size());
}

void Dataset::write_strings(std::span<const std::string> values) {
    const auto ptrs = c_strings(values);
    write_raw(Type::string, ptrs.data(), ptrs.size());
}

void Dataset::read_rows_raw(Type t, std::uint64_t first, std::uint64_t count, void* out) const {
    const auto lock = lock_library();
    const auto what = fmt::format("cannot read rows {}..{} of {}", first, first + count, where());
    const auto d = dims();
    if (d.empty()) {
        if (first != 0 || count != 1) {
            throw Error(what + ": scalar dataset");
        }
        Temp mt(memory_type(t));
        check(H5Dread(id(), mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, out), what);
        return;
    }
    if (first + count > d[0]) {
        throw Error(fmt::format("{}: it has {} rows", what, d[0]));
    }
    if (count == 0) {
        return;
    }
    std::vector<hsize_t> start(d.size(), 0);
    std::vector<hsize_t> cnt(d.begin(), d.end());
    start[0] = first;
    cnt[0] = count;
    Temp fspace(H5Dget_space(id()));
    check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr), what);
    Temp mspace(H5Screate_simple(static_cast<int>(cnt.size()), cnt.data(), nullptr));
    // A boolean file type reads into uint8 or int8 memory through the same
    // enum (HDF5 converts no enum to integers): a flag as 0/1 either way.
    const Type mem = ((t == Type::uint8 || t == Type::int8) && type() == Type::boolean) ? Type::boolean : t;
    Temp mt(memory_type(mem));
    check(H5Dread(id(), mt, mspace, fspace, H5P_DEFAULT, out), what);
}

std::vector<std::string> Dataset::read_strings() const {
    const auto lock = lock_library();
    const auto n = static_cast<std::size_t>(size());
    return read_vlen_strings(n, [&](Id mt, char** buf) {
        Temp ft(H5Dget_type(id()));
        if (H5Tis_variable_str(ft) > 0) {
            check(H5Dread(id(), mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf), "cannot read " + where());
        } else {
            const auto size = H5Tget_size(ft);
            std::vector<char> raw(n * size + 1, '\0');
            check(H5Dread(id(), ft, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "cannot read " + where());
            for (std::size_t i = 0; i < n; ++i) {
                std::string s(raw.data() + i * size, strnlen(raw.data() + i * size, size));
                buf[i] = static_cast<char*>(H5allocate_memory(s.size() + 1, false));
                std::memcpy(buf[i], s.c_str(), s.size() + 1);
            }
        }
    });
}

std::vector<std::byte> Dataset::read_bytes() const {
    const auto lock = lock_library();
    const Type t = type();
    std::vector<std::byte> bytes;
    if (t == Type::string) {
        for (const auto& s : read_strings()) {
            const auto* p = reinterpret_cast<const std::byte*>(s.data());
            bytes.insert(bytes.end(), p, p + s.size());
            bytes.push_back(std::byte{0});
        }
        return bytes;
    }
    bytes.resize(static_cast<std::size_t>(size()) * element_size(t));
    if (!bytes.empty()) {
        Temp mt(memory_type(t));
        check(H5Dread(id(), mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), "cannot read " + where());
    }
    return bytes;
}

std::vector<Dataset::ChunkExtent> Dataset::chunk_extents() const {
    const auto lock = lock_library();
    Temp space(H5Dget_space(id()));
    hsize_t n = 0;
    check(H5Dget_num_chunks(id(), space, &n), "cannot count the chunks of " + where());
    std::vector<ChunkExtent> out;
    out.reserve(n);
    for (hsize_t i = 0; i < n; ++i) {
        unsigned mask = 0;
        haddr_t addr = 0;
        hsize_t size = 0;
        check(H5Dget_chunk_info(id(), space, i, nullptr, &mask, &addr, &size),
              fmt::format("cannot locate chunk {} of {}", i, where()));
        out.push_back({addr, size});
    }
    return out;
}

void Dataset::make_scale(const std::string& name) {
    const auto lock = lock_library();
    check(H5DSset_scale(id(), name.c_str()), "cannot make a dimension scale of " + where());
}

void Dataset::attach_scale(const Dataset& scale, unsigned dim) {
    const auto lock = lock_library();
    check(H5DSattach_scale(id(), scale.id(), dim),
          fmt::format("cannot attach {} as scale {} of {}", scale.where(), dim, where()));
}

bool Dataset::is_scale() const {
    const auto lock = lock_library();
    const auto yes = H5DSis_scale(id());
    check(static_cast<herr_t>(yes < 0 ? -1 : 0), "cannot inspect the dimension scales of " + where());
    return yes > 0;
}

std::vector<std::string> Dataset::attached_scales(unsigned dim) const {
    const auto lock = lock_library();
    const auto what = fmt::format("cannot list the scales of dimension {} of {}", dim, where());
    std::vector<std::string> out;
    if (H5DSget_num_scales(id(), dim) <= 0) {
        H5Eclear2(H5E_DEFAULT);  // none attached (or no such dimension)
        return out;
    }
    int index = 0;
    check(H5DSiterate_scales(
              id(), dim, &index,
              [](hid_t, unsigned, hid_t scale, void* data) -> herr_t {
                  const auto len = H5Iget_name(scale, nullptr, 0);
                  std::string name(static_cast<std::size_t>(std::max<ssize_t>(len, 0)), '\0');
                  H5Iget_name(scale, name.data(), name.size() + 1);
                  static_cast<std::vector<std::string>*>(data)->push_back(std::move(name));
                  return 0;
              },
              &out),
          what);
    return out;
}

// --- groups -------------------------------------------------------------------

Group Group::create_group(const std::string& name) {
    const auto lock = lock_library();
    Temp gcpl(H5Pcreate(H5P_GROUP_CREATE));
    H5Pset_obj_track_times(gcpl, false);
    const auto w = join_path(where(), name);
    return Group(detail::Handle(
        check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), "cannot create group " + w), w));
}

Group Group::open_group(const std::string& name) const {
    const auto lock = lock_library();
    const auto w = join_path(where(), name);
    if (!exists(name)) {
        throw Error(fmt::format("missing group {}", w));
    }
    return Group(detail::Handle(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), "cannot open group " + w), w));
}

bool Group::exists(const std::string& path) const {
    const auto lock = lock_library();
    // H5Lexists fails on a missing intermediate, so walk the path.
    std::string prefix = path.starts_with('/') ? "/" : "";
    std::size_t pos = prefix.size();
    while (pos <= path.size()) {
        const auto next = path.find('/', pos);
        const auto part = path.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
        if (!part.empty()) {
            prefix += part;
            if (H5Lexists(id(), prefix.c_str(), H5P_DEFAULT) <= 0) {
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
}

Dataset Group::create_dataset(const std::string& name, Type type, std::vector<std::uint64_t> dims,
                              const DatasetOptions& options) {
    const auto lock = lock_library();
    const auto w = join_path(where(), name);
    const auto what = "cannot create dataset " + w;
    std::vector<hsize_t> hd(dims.begin(), dims.end());
    std::vector<hsize_t> maxd = hd;
    if (options.extensible) {
        if (hd.empty()) {
            throw Error(what + ": an extensible dataset needs a rank");
        }
        maxd[0] = H5S_UNLIMITED;
    }
    Temp space(hd.empty() ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(hd.size()), hd.data(), maxd.data()));
    Temp dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_obj_track_times(dcpl, false);
    const bool chunked = !options.chunk.empty();
    if (!chunked && (options.extensible || options.gzip_level > 0 || options.shuffle || options.fletcher32)) {
        throw Error(what + ": filters and extensible datasets need a chunk shape");
    }
    if (chunked) {
        if (options.chunk.size() != hd.size()) {
            throw Error(fmt::format("{}: chunk rank {} for a dataset of rank {}", what, options.chunk.size(), hd.size()));
        }
        std::vector<hsize_t> chunk(options.chunk.begin(), options.chunk.end());
        check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), what);
        if (options.shuffle) {
            check(H5Pset_shuffle(dcpl), what);
        }
        if (options.gzip_level > 0) {
            check(H5Pset_deflate(dcpl, static_cast<unsigned>(options.gzip_level)), what);
        }
        if (options.fletcher32) {
            check(H5Pset_fletcher32(dcpl), what);
        }
    }
    Temp ft(file_type(type));
    // Writers append whole chunks: no chunk cache, so each chunk is filtered
    // and written by the write call itself (on the writer's thread), not
    // later when the cache evicts it or the file closes.
    Temp dapl(H5Pcreate(H5P_DATASET_ACCESS));
    if (chunked) {
        check(H5Pset_chunk_cache(dapl, 0, 0, 1.0), what);
    }
    return Dataset(detail::Handle(check(H5Dcreate2(id(), name.c_str(), ft, space, H5P_DEFAULT, dcpl, dapl), what), w));
}

Dataset Group::open_dataset(const std::string& path) const {
    const auto lock = lock_library();
    const auto w = join_path(where(), path);
    if (!exists(path)) {
        throw Error(fmt::format("missing dataset {}", w));
    }
    return Dataset(detail::Handle(check(H5Dopen2(id(), path.c_str(), H5P_DEFAULT), "cannot open dataset " + w), w));
}

std::string dimension_only_name(std::uint64_t size) {
    return fmt::format("{}{:10}", dimension_only_prefix, size);
}

Dataset Group::create_dimension(const std::string& name, std::uint64_t size) {
    const auto lock = lock_library();
    const auto w = join_path(where(), name);
    const auto what = "cannot create dimension " + w;
    const hsize_t d = size;
    Temp space(check(H5Screate_simple(1, &d, nullptr), what));
    Temp dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_obj_track_times(dcpl, false);
    // Contiguous and allocated late: never written, it has no storage (and
    // reads as its fill value, 0).
    check(H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE), what);
    Temp ft(file_type(Type::float32));
    Dataset ds(detail::Handle(check(H5Dcreate2(id(), name.c_str(), ft, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), what), w));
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
    std::vector<Member> out;
    H5G_info_t info{};
    check(H5Gget_info(id(), &info), "cannot list " + where());
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        const auto len = H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        std::string n(static_cast<std::size_t>(std::max<ssize_t>(len, 0)), '\0');
        H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, n.data(), n.size() + 1, H5P_DEFAULT);
        H5O_info_t oinfo{};
        check(H5Oget_info_by_name2(id(), n.c_str(), &oinfo, H5O_INFO_BASIC, H5P_DEFAULT),
              "cannot inspect " + join_path(where(), n));
        out.push_back({std::move(n), oinfo.type == H5O_TYPE_GROUP});
    }
    std::sort(out.begin(), out.end(), [](const Member& a, const Member& b) { return a.name < b.name; });
    return out;
}

// --- files --------------------------------------------------------------------

File File::create(const std::filesystem::path& path) {
    const auto lock = lock_library();
    Temp fcpl(H5Pcreate(H5P_FILE_CREATE));
    H5Pset_obj_track_times(fcpl, false);
    Temp fapl(H5Pcreate(H5P_FILE_ACCESS));
    // Fixed bounds, so the format does not follow the library's defaults; and
    // 1.10's format, whose metadata (superblock, object headers, chunk
    // indexes) all carry checksums: damage to them is an error, not a wrong
    // read.
    check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110), "cannot set library version bounds");
    return from_id(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl),
                         fmt::format("cannot create '{}'", path.string())),
                   path);
}

bool is_hdf5(const std::filesystem::path& path) {
    const auto lock = lock_library();
    const bool yes = H5Fis_hdf5(path.c_str()) > 0;
    H5Eclear2(H5E_DEFAULT);
    return yes;
}

File File::open_with(const std::filesystem::path& path, unsigned flags) {
    const auto lock = lock_library();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw Error(fmt::format("cannot open '{}': no such file", path.string()));
    }
    if (!is_hdf5(path)) {
        throw Error(fmt::format("cannot open '{}': not an HDF5 file", path.string()));
    }
    return from_id(check(H5Fopen(path.c_str(), flags, H5P_DEFAULT), fmt::format("cannot open '{}'", path.string())),
                   path);
}

File File::from_id(Id id, const std::filesystem::path& path) {
    const auto lock = lock_library();
    File f;
    f.m_path = path;
    f.m_file = detail::Handle(id, path.string());
    f.m_root = Group(detail::Handle(check(H5Gopen2(f.m_file.id(), "/", H5P_DEFAULT),
                                          fmt::format("cannot open {}:/", path.string())),
                                    path.string() + ":/"));
    return f;
}

File File::open(const std::filesystem::path& path) { return open_with(path, H5F_ACC_RDONLY); }

File File::open_for_update(const std::filesystem::path& path) { return open_with(path, H5F_ACC_RDWR); }

void File::close() {
    const auto lock = lock_library();
    if (!m_file.valid()) {
        return;
    }
    m_root = Group();
    check(H5Fflush(m_file.id(), H5F_SCOPE_GLOBAL), fmt::format("cannot flush '{}'", m_path.string()));
    m_file.close();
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

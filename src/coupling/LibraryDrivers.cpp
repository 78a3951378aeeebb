#include "coupling/LibraryDrivers.h"

#include "core/Error.h"
#include "granular/PluginLibrary.h"

namespace grit
{
namespace
{

class LibraryWheelDriver : public WheelDriver
{
public:
    LibraryWheelDriver(const grit_wheel_driver_type& t, void* d) : mType(t), mDriver(d) {}
    ~LibraryWheelDriver() override { mType.destroy(mDriver); }
    std::string Name() const override { return mType.name; }
    WheelCommand Command(const WheelState& st) override
    {
        const grit_wheel_state s = {st.time, st.axleHeight, st.radius};
        grit_wheel_command c = {};
        mType.command(mDriver, &s, &c);
        WheelCommand w;
        w.carriageSpeed = c.carriage_speed;
        w.omega = c.omega;
        w.sliderDriven = c.slider_driven != 0;
        w.sliderVelocity = c.slider_velocity;
        w.maxSliderForce = c.max_slider_force;
        return w;
    }
    std::vector<Real> SaveState() const override
    {
        std::vector<Real> s(mType.state_size ? mType.state_size(mDriver) : 0);
        if (!s.empty()) mType.save_state(mDriver, s.data());
        return s;
    }
    void LoadState(const std::vector<Real>& s) override
    {
        const std::size_t n = mType.state_size ? mType.state_size(mDriver) : 0;
        Require(s.size() == n, "driver ", mType.name, ": saved state has ", s.size(), " numbers, expected ",
                n);
        if (n) mType.load_state(mDriver, s.data());
    }

private:
    grit_wheel_driver_type mType;
    void* mDriver;
};

class LibraryJointDriver : public JointDriver
{
public:
    LibraryJointDriver(const grit_joint_driver_type& t, void* d) : mType(t), mDriver(d) {}
    ~LibraryJointDriver() override { mType.destroy(mDriver); }
    std::string Name() const override { return mType.name; }
    JointCommand Command(Real time) override
    {
        grit_joint_command c = {};
        mType.command(mDriver, time, &c);
        JointCommand j;
        j.torqueMode = c.torque_mode != 0;
        j.speed = c.speed;
        j.maxTorque = c.max_torque;
        j.torque = c.torque;
        return j;
    }

private:
    grit_joint_driver_type mType;
    void* mDriver;
};

int RegisterWheel(void* registry, const grit_wheel_driver_type* type)
{
    if (!type || !type->name || !type->create || !type->destroy || !type->command) return 1;
    if (type->state_size && (!type->save_state || !type->load_state)) return 1;
    return RegisterLibraryType<WheelDriver, LibraryWheelDriver>(*static_cast<DriverRegistry*>(registry),
                                                                *type);
}

int RegisterJoint(void* registry, const grit_joint_driver_type* type)
{
    if (!type || !type->name || !type->create || !type->destroy || !type->command) return 1;
    return RegisterLibraryType<JointDriver, LibraryJointDriver>(*static_cast<JointDriverRegistry*>(registry),
                                                                *type);
}

} // namespace

void LoadDriverLibrary(const std::string& path, DriverRegistry* wheel, JointDriverRegistry* joint)
{
    PluginTargets t;
    if (wheel)
    {
        t.wheelDrivers = wheel;
        t.registerWheelDriver = RegisterWheel;
    }
    if (joint)
    {
        t.jointDrivers = joint;
        t.registerJointDriver = RegisterJoint;
    }
    LoadPluginLibrary(path, t);
}

} // namespace grit

#pragma once
// Constants of subroutines FUNC, FUNX and COEFF (spec sections 3 and 4), as printed.
#include "f15/reference/scalar.hpp"

namespace f15::reference {

template <class T> T DEGRAD() { return LIT(57.29577951); }  // FUNX and COEFF both print this value
template <class T> T G() { return LIT(32.1740); }
template <class T> T BWING() { return LIT(42.8); }
template <class T> T CWING() { return LIT(15.94); }
template <class T> T SREF() { return LIT(608.0); }
template <class T> T RHO() { return LIT(0.0012673); }  // 20,000 ft, held constant

// K constants as printed in FUNC (the model uses these, not the formulas; spec section 4).
template <class T> T K1() { return LIT(3.350088890e-04); }
template <class T> T K5() { return LIT(-3.924646781e-02); }
template <class T> T K7() { return LIT(-5.349596105e-03); }
template <class T> T K8() { return LIT(3.685650971e-05); }
template <class T> T K9() { return LIT(0.9689713119); }
template <class T> T K10() { return LIT(-6.001680471e-03); }
template <class T> T K12() { return LIT(0.79747314581); }
template <class T> T K13() { return LIT(-9.615755341e-03); }
template <class T> T K14() { return LIT(6.472745847e-04); }
template <class T> T K15() { return LIT(-0.754990553922); }
template <class T> T K16() { return K13<T>(); }  // FUNC's last assignment: K16 = K13
template <class T> T K17() { return LIT(8.822851558e-05); }

// Flex, speedbrake and canopy factors (spec section 7).
template <class T> T DTFLX5() { return LIT(0.975); }
template <class T> T DRFLX5() { return LIT(0.89); }
template <class T> T DTFLX1() { return LIT(0.9750); }
template <class T> T DRFLX1() { return LIT(0.850); }
template <class T> T DTFLX3() { return LIT(0.9750); }
template <class T> T DRFLX3() { return LIT(0.890); }
template <class T> T EPA43() { return LIT(1.0); }
template <class T> T DCNB() { return LIT(-2.5E-4); }

}  // namespace f15::reference

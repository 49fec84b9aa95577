<?xml version="1.0"?>
<!-- 30 links with a box each: one revolute joint, then a chain of fixed joints (test_urdf: the
     self-collision notes name 8 pairs per reason and count the rest). -->
<robot name="fixed_chain">
  <link name="l0"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l1"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l2"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l3"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l4"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l5"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l6"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l7"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l8"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l9"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l10"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l11"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l12"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l13"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l14"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l15"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l16"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l17"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l18"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l19"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l20"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l21"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l22"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l23"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l24"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l25"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l26"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l27"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l28"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="l29"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="fixed"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j4" type="fixed"><parent link="l3"/><child link="l4"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j5" type="fixed"><parent link="l4"/><child link="l5"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j6" type="fixed"><parent link="l5"/><child link="l6"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j7" type="fixed"><parent link="l6"/><child link="l7"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j8" type="fixed"><parent link="l7"/><child link="l8"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j9" type="fixed"><parent link="l8"/><child link="l9"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j10" type="fixed"><parent link="l9"/><child link="l10"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j11" type="fixed"><parent link="l10"/><child link="l11"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j12" type="fixed"><parent link="l11"/><child link="l12"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j13" type="fixed"><parent link="l12"/><child link="l13"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j14" type="fixed"><parent link="l13"/><child link="l14"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j15" type="fixed"><parent link="l14"/><child link="l15"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j16" type="fixed"><parent link="l15"/><child link="l16"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j17" type="fixed"><parent link="l16"/><child link="l17"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j18" type="fixed"><parent link="l17"/><child link="l18"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j19" type="fixed"><parent link="l18"/><child link="l19"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j20" type="fixed"><parent link="l19"/><child link="l20"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j21" type="fixed"><parent link="l20"/><child link="l21"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j22" type="fixed"><parent link="l21"/><child link="l22"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j23" type="fixed"><parent link="l22"/><child link="l23"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j24" type="fixed"><parent link="l23"/><child link="l24"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j25" type="fixed"><parent link="l24"/><child link="l25"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j26" type="fixed"><parent link="l25"/><child link="l26"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j27" type="fixed"><parent link="l26"/><child link="l27"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j28" type="fixed"><parent link="l27"/><child link="l28"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j29" type="fixed"><parent link="l28"/><child link="l29"/><origin xyz="0 0 0.1"/></joint>
</robot>

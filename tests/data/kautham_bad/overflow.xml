<?xml version="1.0"?>
<!-- The smallest problem file kautham_to_scene.py converts: the template of the bad files here
     (tests/cmake/reliability_tests.cmake); good.json is its conversion. -->
<Problem name="" topology="SE3">
	<Robot robot="robots/TX90_RHand.dh" scale="1.0">
		<Home TH="180.0" WZ="1.0" WY="0.0" WX="0.0" Z="0.0" Y="230.1" X="-200.5" />
	</Robot>
	<Obstacle obstacle="obstacles/can.wrl" scale="1000.0">
		<Home TH="90.0" WZ="0.0" WY="0.0" WX="1.0" Z="560.0" Y="1100.0" X="-470.0" />
	</Obstacle>
	<Obstacle obstacle="cube_huge.iv" scale="1e300">
		<Home TH="60.0" WZ="1.0" WY="0.0" WX="0.0" Z="755.0" Y="1060.0" X="-420.0" />
	</Obstacle>
	<Controls robot="controls/TX90_6dof_RHand_thumb4PMD.cntr" />
	<Planner>
		<Queries>
			<Query>
				<Init dim="11">0.373 0.359 0.969 0.332 0.6 0.837 1.0 0.5 0 0.698 0.881</Init>
				<Goal dim="11">0.271 0.597 0.81 0.477 0.304 0.688 0.285 0.589 0.302 0.892 0.529</Goal>
			</Query>
		</Queries>
	</Planner>
</Problem>

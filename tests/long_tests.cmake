# Runs at CTest time, after the GoogleTest programs' discovered test lists are read (tests/
# CMakeLists.txt appends it to TEST_INCLUDE_FILES): every unit test gets the label `quick`
# except those named here, which get `long`. `ctest -L quick` is the edit-compile-test loop;
# `ctest -L long` the checks that take seconds each (large packings, long creep histories, thread
# counts at 45,000 discs). A test goes here when it takes more than about 4 s alone on one core.
set(tbc_long_tests
  effects.BondFailure.BarUnderForceBeyondItsStrengthStopsWithAMessage
  effects.BondFailure.CrackedBarResumesBitForBit
  effects.BondFailure.EnergyToPullARandomBarApartIsGcTimesTheBrokenSectionsAtTwoDiscSizes
  effects.Checkpoint.DynamicRelaxationRouteMatchesImplicitAndResumes
  effects.Checkpoint.DynamicRelaxationRouteWithCreepMatchesImplicit
  effects.CreepPatchTest.BendingIsNotAPatchTest
  effects.CreepPatchTest.IssueFourCasesWithinOnePercentAt1000Discs
  effects.HardCases.NortonFiveToTwentyPercentInOneTenOrAThousandSteps
  effects.HardCases.NortonFiveToTwentyPercentInOneTenOrAThousandStepsWithTheHalo
  effects.NortonCreep.HaloCellsExponentThreeWithinOnePercentAt4000Discs
  effects.NortonCreep.HaloCellsNEqualsOneAndShearWithinOnePercent
  effects.NortonCreep.TensileXWithinOnePercentWithLaguerreCells
  effects.ReferenceCell.FourEffectsOverTheThermalCycle
  effects.TgoGrowthStrain.NormalStrainOnlyLiftsTheFreeTop
  fem.FemCcx.CreepDwellRelaxesTheBondCoat
  fem.FemCcx.FlatTrilayerMatchesTheExactSolution
  image.RealSemScaled.FourTimesThePixels
  image.SyntheticSem.TwoLayersWithoutOxideAreRefused
  lattice.InternalForces.CaseCoversEveryRoute
  lattice.InternalForces.CorotationalMatchesPublicKernel
  lattice.InternalForces.NonFiniteForceNamesTheFirstBond
  lattice.InternalForces.SameBitsAsSerialScatter
  lattice.InternalForces.SameBitsForAnyThreadCount
  lattice.InternalForces.TopologyChangeIsSeen
  packing.Grading.ReferenceCellNearAndFarRadii
  packing.Seeds/CellSeeds.InterfacesAreNoSeamOfHoles/1
  packing.Seeds/CellSeeds.InterfacesAreNoSeamOfHoles/2
  scene.RunCheckpoint.ExplicitRunStoppedAndResumedIsBitIdentical
  scene.Scene.ImplicitAndExplicitRunsAgree
  solver.Calibration.GradedZonesCarryTheUniformStress
  solver.Explicit.RelaxationAgreesWithImplicit
  solver.Explicit.SameBitsForAnyThreadCount)

# tbc_unit_test_libs is set by the generated file that includes this one.
set(tbc_found_tests "")
foreach(lib ${tbc_unit_test_libs})
  if(NOT DEFINED test_${lib}_TESTS)  # the program is not built yet: its tests are not listed
    continue()
  endif()
  foreach(test ${test_${lib}_TESTS})
    list(APPEND tbc_found_tests ${test})
    list(FIND tbc_long_tests ${test} at)  # (list(FIND): if(IN_LIST) needs a policy set here)
    if(at GREATER -1)
      set_tests_properties(${test} PROPERTIES LABELS long)
    else()
      set_tests_properties(${test} PROPERTIES LABELS quick)
    endif()
  endforeach()
  # A name above that its program no longer has (a renamed test) would let that test into quick.
  foreach(test ${tbc_long_tests})
    list(FIND tbc_found_tests ${test} at)
    if(test MATCHES "^${lib}\\." AND at EQUAL -1)
      message(WARNING "tests/long_tests.cmake names ${test}, which test_${lib} does not have")
    endif()
  endforeach()
endforeach()
